/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::particleForces::pressureGradient

Description
    Force of the (non-hydrostatic) pressure gradient (paper eq. 17):

        f = -V_p grad(p_dyn) = -V_p rho_f grad(p)     (p kinematic)

    Its reaction is carried by the -eps grad p term in model A and enters
    F_B in model B (eqs. 13, 15).  Needs grad(p).

    Sub-dictionary (couplingProperties/forces):

        pressureGradient
        {
            // no entries
        }

SourceFiles
    pressureGradient.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_particleForces_pressureGradient_H
#define lsfb_particleForces_pressureGradient_H

#include "particleForce.H"

namespace Foam
{
namespace lsfb
{
namespace particleForces
{

class pressureGradient
:
    public particleForce
{

public:

    //- Runtime type information
    TypeName("pressureGradient");


    // Constructors

        //- Construct from its sub-dictionary
        explicit pressureGradient(const dictionary& dict);


    //- Destructor
    virtual ~pressureGradient() = default;


    // Member Functions

        virtual bool needsGradP() const
        {
            return true;
        }

        //- Model A: carried by -eps grad p; model B: in F_B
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
