/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::dragModels::Beetstra

Description
    Beetstra, van der Hoef and Kuipers (2007) monodisperse drag (paper
    eqs. 29-30):

        beta = 3 pi mu d eps F(eps, Re_p),   phi = 1 - eps
        F = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))
          + 0.413 Re/(24 eps^2) (1/eps + 3 eps phi + 8.4 Re^-0.343)
                                / (1 + 10^(3 phi) Re^(-(1 + 4 phi)/2))

    Note: the paper prints eps^2 (1 + 1.5 eps^0.5) in the second term; the
    original has the solid fraction under the square root (it must give
    F -> 1, Stokes drag, as eps -> 1 and Re -> 0), which is what is coded.
    The paper's eq. 29 also drops mu from the Stokes normalisation
    3 pi mu d (u - v); it is restored here.  Beetstra et al. normalise by
    the Stokes drag of the superficial slip, F = f_d/(3 pi mu d eps (u - v))
    (Re_p = eps rho |u - v| d/mu is built on the same superficial slip), so
    beta carries a factor eps that eq. 29's printed form hides.  In a packed
    bed at low Re this gives Carman-Kozeny's pressure drop
    (test/packedBedErgun); without the eps it would be 1/eps too large.

    Sub-dictionary (couplingProperties/forces):

        drag
        {
            model   Beetstra;
        }

SourceFiles
    Beetstra.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_dragModels_Beetstra_H
#define lsfb_dragModels_Beetstra_H

#include "dragModel.H"

namespace Foam
{
namespace lsfb
{
namespace dragModels
{

class Beetstra
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("Beetstra");


    // Constructors

        //- Construct from forces/drag
        explicit Beetstra(const dictionary& dict);


    //- Destructor
    virtual ~Beetstra() = default;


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
