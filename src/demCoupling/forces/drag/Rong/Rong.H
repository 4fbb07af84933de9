/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::dragModels::Rong

Description
    Rong et al. (2013) drag as coded in the paper's software
    (paper eqs. 25, 26, 28):

        beta = 1/2 C_D0 (pi d^2/4) rho_f |u - v| eps^(2 - chi)
        chi  = 2.65 (eps + 1)
             - (5.3 - 3.5 eps) eps^2 exp(-(1.5 - log10 Re_p)^2/2)

    with Dalla Valle's C_D0 = (0.63 + 4.8/sqrt(Re_p))^2 (eq. 26),
    Re_p = eps rho_f |u - v| d/mu and u the interstitial velocity.

    Sub-dictionary (couplingProperties/forces):

        drag
        {
            model   Rong;
        }

SourceFiles
    Rong.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_dragModels_Rong_H
#define lsfb_dragModels_Rong_H

#include "dragModel.H"

namespace Foam
{
namespace lsfb
{
namespace dragModels
{

class Rong
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("Rong");


    // Constructors

        //- Construct from forces/drag
        explicit Rong(const dictionary& dict);


    //- Destructor
    virtual ~Rong() = default;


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
