/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::dragModel

Description
    Abstract base of the drag laws: f_d = beta (u - v) (paper eq. 20) with
    beta [kg/s] the per-particle interphase momentum transfer coefficient.
    Returned entirely as the implicit coefficient Sp, so both the DEM and the
    fluid momentum equation treat the drag implicitly.

    Selected by couplingProperties/forces/drag/model:

        drag
        {
            model   Rong;   // DiFelice | Rong | Beetstra | Gidaspow |
                            // DallaValle | SchillerNaumann
        }

    Re_p = eps rho_f |u - v| d_p / mu everywhere (eq. 23), u interstitial.

SourceFiles
    dragModel.C
    dragModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_dragModel_H
#define lsfb_dragModel_H

#include "particleForce.H"

namespace Foam
{
namespace lsfb
{

class dragModel
:
    public particleForce
{
public:

    //- Runtime type information
    TypeName("dragModel");

    // Declare run-time constructor selection table
    declareRunTimeSelectionTable
    (
        autoPtr,
        dragModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Construct from forces/drag
        explicit dragModel(const dictionary& dict);


    // Selectors

        //- Select from the entry "model" of dict (forces/drag)
        static autoPtr<dragModel> New(const dictionary& dict);


    //- Destructor
    virtual ~dragModel() = default;


    // Member Functions

        //- Shown in the log as drag(<law>)
        virtual word modelName() const;

        //- Entries of forces/drag
        virtual wordList keywords() const
        {
            return wordList({"model"});
        }

        //- The drag reaction enters the fluid in both VANS models
        virtual bool entersFluid(const vansModel) const
        {
            return true;
        }

        //- Per-particle coefficient beta [kg/s]
        //  \param eps   void fraction
        //  \param Re    particle Reynolds number (eq. 23)
        //  \param d     particle diameter [m]
        //  \param magUr slip speed |u - v| [m/s]
        //  \param rho   fluid density [kg/m3]
        //  \param mu    dynamic viscosity [Pa s]
        virtual scalar beta
        (
            const scalar eps,
            const scalar Re,
            const scalar d,
            const scalar magUr,
            const scalar rho,
            const scalar mu
        ) const = 0;

        //- Drag on one particle: Su = 0, Sp = beta
        virtual forceSuSp calc
        (
            const particleState& p,
            const fluidData& fluid
        ) const;


    // Helpers shared by the laws

        //- Dalla Valle's single-particle coefficient (eq. 26) times |u - v|,
        //  written without the 1/sqrt(Re) singularity at zero slip:
        //  C_D0 |u - v| = (0.63 sqrt|u-v| + 4.8 sqrt(mu/(eps rho d)))^2
        static scalar CdDallaValleTimesUr
        (
            const scalar eps,
            const scalar d,
            const scalar magUr,
            const scalar rho,
            const scalar mu
        );

        //- Schiller-Naumann single-particle coefficient (eq. 22) times
        //  |u - v|: 24/Re (1 + 0.15 Re^0.687) below Re = 1000, else 0.44
        static scalar CdSchillerNaumannTimesUr
        (
            const scalar eps,
            const scalar Re,
            const scalar d,
            const scalar magUr,
            const scalar rho,
            const scalar mu
        );

        //- Re floor used inside logarithms and negative powers
        static constexpr scalar ReSmall = 1e-12;
};

} // End namespace lsfb
} // End namespace Foam

#endif
