/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::particleForces::viscousStress

Description
    Force of the viscous stress divergence (paper eq. 19):

        f = V_p div(tau) = V_p rho_f div(nu (grad u + grad u^T
                                            - 2/3 div(u) I))

    Its reaction is carried by the eps div tau term in model A and enters
    F_B in model B.  Needs div(tau).

    Sub-dictionary (couplingProperties/forces):

        viscousStress
        {
            // no entries
        }

SourceFiles
    viscousStress.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_particleForces_viscousStress_H
#define lsfb_particleForces_viscousStress_H

#include "particleForce.H"

namespace Foam
{
namespace lsfb
{
namespace particleForces
{

class viscousStress
:
    public particleForce
{

public:

    //- Runtime type information
    TypeName("viscousStress");


    // Constructors

        //- Construct from its sub-dictionary
        explicit viscousStress(const dictionary& dict);


    //- Destructor
    virtual ~viscousStress() = default;


    // Member Functions

        virtual bool needsDivTau() const
        {
            return true;
        }

        //- Model A: carried by eps div tau; model B: in F_B
        virtual bool entersFluid(const vansModel model) const
        {
            return model == vansModel::B;
        }

        virtual forceSuSp calc
        (
            const particleState& p,
            const fluidData& fluid
        ) const;

        virtual void writeCoeffs(Ostream& os) const;
};

} // End namespace particleForces
} // End namespace lsfb
} // End namespace Foam

#endif
