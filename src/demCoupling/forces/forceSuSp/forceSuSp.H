/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::forceSuSp

Description
    The result of one fluid-particle force model for one particle, split as

        f = Su + Sp (u - v)

    Su: explicit part [N]; Sp: implicit coefficient [kg/s] multiplying the
    slip velocity (u the interstitial fluid velocity at the particle, v the
    particle velocity).  The DEM treats Sp implicitly in its velocity update
    and the fluid treats it implicitly in the momentum equation, which is
    what keeps a stiff drag stable (same idea as OpenFOAM's forceSuSp).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef lsfb_forceSuSp_H
#define lsfb_forceSuSp_H

#include "vector.H"

namespace Foam
{
namespace lsfb
{

struct forceSuSp
{
    //- Explicit force [N]
    vector Su = Zero;

    //- Implicit coefficient [kg/s]: contributes Sp (u - v)
    scalar Sp = 0;

    forceSuSp() = default;

    forceSuSp(const vector& su, const scalar sp)
    :
        Su(su),
        Sp(sp)
    {}

    void operator+=(const forceSuSp& f)
    {
        Su += f.Su;
        Sp += f.Sp;
    }
};

} // End namespace lsfb
} // End namespace Foam

#endif
