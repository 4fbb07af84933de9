/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::dragModels::DiFelice

Description
    Di Felice (1994) drag as written in the paper (eqs. 25-27):

        beta = 1/2 C_D0 (pi d^2/4) rho_f |u - v| eps^(2 - chi)
        chi  = 3.7 - 0.65 exp(-(1.5 - log10 Re_p)^2/2)

    with Dalla Valle's C_D0 = (0.63 + 4.8/sqrt(Re_p))^2 (eq. 26).

    Sub-dictionary (couplingProperties/forces):

        drag
        {
            model   DiFelice;
        }

SourceFiles
    DiFelice.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_dragModels_DiFelice_H
#define lsfb_dragModels_DiFelice_H

#include "dragModel.H"

namespace Foam
{
namespace lsfb
{
namespace dragModels
{

class DiFelice
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("DiFelice");


    // Constructors

        //- Construct from forces/drag
        explicit DiFelice(const dictionary& dict);


    //- Destructor
    virtual ~DiFelice() = default;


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
