/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Description
    The two forms of the volume-averaged Navier-Stokes equations
    (Zhou et al. 2010; paper eqs. 12-15):

    A (Set II): rho_f [d(eps u)/dt + div(eps u u)] = -eps grad p
                + eps div tau - F_A,   F_A = sum(f_d + f'')/V     (12-13)
    B (Set I):  rho_f [d(eps u)/dt + div(eps u u)] = -grad p
                + div tau - F_B,       F_B = sum(f_d + f_gradp + f_divtau
                                                 + f'')/V         (14-15)

    With p excluding the hydrostatic part, the buoyancy (eq. 18) is the
    hydrostatic share of the pressure force and does not enter either
    fluid equation: in model B, -grad p_total + eps rho_f g - F_B,total
    reduces to -grad p - F_B with F_B free of buoyancy.  Both forms then
    give the total bed pressure drop M (rho_p - rho_f) g/(rho_p A) (eq. 35).

\*---------------------------------------------------------------------------*/

#ifndef lsfb_vansModel_H
#define lsfb_vansModel_H

namespace Foam
{
namespace lsfb
{

enum class vansModel
{
    A,
    B
};

} // End namespace lsfb
} // End namespace Foam

#endif
