/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::dragModels::SchillerNaumann

Description
    Isolated-particle drag with the Schiller-Naumann coefficient (eq. 22):

        beta = 1/2 C_D (pi d^2/4) rho_f |u - v|,
        C_D = 24/Re (1 + 0.15 Re^0.687) (Re < 1000), 0.44 (Re >= 1000),
        Re = rho_f |u - v| d/mu

    No void-fraction correction (eps = 1 in Re).

    Sub-dictionary (couplingProperties/forces):

        drag
        {
            model   SchillerNaumann;
        }

SourceFiles
    SchillerNaumann.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_dragModels_SchillerNaumann_H
#define lsfb_dragModels_SchillerNaumann_H

#include "dragModel.H"

namespace Foam
{
namespace lsfb
{
namespace dragModels
{

class SchillerNaumann
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("SchillerNaumann");


    // Constructors

        //- Construct from forces/drag
        explicit SchillerNaumann(const dictionary& dict);


    //- Destructor
    virtual ~SchillerNaumann() = default;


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
