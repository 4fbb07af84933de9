/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::dragModels::DallaValle

Description
    Isolated-particle drag with Dalla Valle's coefficient (eq. 26):

        beta = 1/2 C_D0 (pi d^2/4) rho_f |u - v|,
        C_D0 = (0.63 + 4.8/sqrt(Re))^2,   Re = rho_f |u - v| d/mu

    No void-fraction correction (eps = 1 in Re): the single-particle law
    behind Di Felice and Rong, used for settling tests.

    Sub-dictionary (couplingProperties/forces):

        drag
        {
            model   DallaValle;
        }

SourceFiles
    DallaValle.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_dragModels_DallaValle_H
#define lsfb_dragModels_DallaValle_H

#include "dragModel.H"

namespace Foam
{
namespace lsfb
{
namespace dragModels
{

class DallaValle
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("DallaValle");


    // Constructors

        //- Construct from forces/drag
        explicit DallaValle(const dictionary& dict);


    //- Destructor
    virtual ~DallaValle() = default;


    // Member Functions

        //- Per-particle coefficient beta [kg/s]
        virtual scalar beta
        (
            const scalar eps,
            const scalar Re,
            const scalar d,
            const scalar magUr,
            const scalar rho,
            const scalar mu
        ) const;

        //- The formula, for the start-up log
        virtual void writeCoeffs(Ostream& os) const;
};

} // End namespace dragModels
} // End namespace lsfb
} // End namespace Foam

#endif
