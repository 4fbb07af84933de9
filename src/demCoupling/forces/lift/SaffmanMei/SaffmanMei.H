/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::liftModels::SaffmanMei

Description
    Saffman (1965) shear lift with Mei's (1992) finite-Re correction
    (paper eqs. 31-34):

        f = 1.615 C_s d^2 (mu rho_f)^1/2 |w|^-1/2 ((u - v) x w),  w = curl u
        alpha = d |w|/(2 |u - v|)
        C_s = (1 - 0.3314 alpha^1/2) exp(-Re_p/10) + 0.3314 alpha^1/2,
                                                          Re_p <= 40
            = 0.0524 (alpha Re_p)^1/2,                    Re_p >  40

    The constant: Saffman, J. Fluid Mech. 22 (1965) 385-400, gives the lift
    6.46/4 mu d^2 |u - v| |w|^1/2/nu^1/2 = 1.615 ...; Mei, Int. J. Multiphase
    Flow 18 (1992) 145-147, keeps it.  The paper's eq. 31 prints 1.161, a
    misprint (the paper's code uses 1.615).

    Needs the vorticity field (computed only when this model is active).

        lift
        {
            model   SaffmanMei;
        }

SourceFiles
    SaffmanMei.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_liftModels_SaffmanMei_H
#define lsfb_liftModels_SaffmanMei_H

#include "liftModel.H"

namespace Foam
{
namespace lsfb
{
namespace liftModels
{

class SaffmanMei
:
    public liftModel
{
public:

    //- Saffman's constant 6.46/4
    static constexpr scalar saffmanConstant = 1.615;

    //- Runtime type information
    TypeName("SaffmanMei");


    // Constructors

        //- Construct from forces/lift
        explicit SaffmanMei(const dictionary& dict);


    //- Destructor
    virtual ~SaffmanMei() = default;


    // Member Functions

        virtual bool needsVorticity() const
        {
            return true;
        }

        //- The lift for a slip ur and vorticity w (N); used by calc and
        //  by the tests
        static vector force
        (
            const vector& ur,
            const vector& w,
            const scalar Re,
            const scalar d,
            const scalar rho,
            const scalar mu
        );

        //- Mei's coefficient C_s(alpha, Re_p) (eq. 33)
        static scalar Cs(const scalar alpha, const scalar Re);

        virtual forceSuSp calc
        (
            const particleState& p,
            const fluidData& fluid
        ) const;

        virtual void writeCoeffs(Ostream& os) const;
};

} // End namespace liftModels
} // End namespace lsfb
} // End namespace Foam

#endif
