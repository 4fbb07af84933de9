/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::particleForces::buoyancy

Description
    Archimedes force (paper eq. 18), applied explicitly because the
    solver's pressure excludes the hydrostatic part:

        f = -V_p rho_f g

    It is the hydrostatic share of the pressure force, so its reaction
    enters neither fluid equation (see vansModel.H).

    Sub-dictionary (couplingProperties/forces):

        buoyancy
        {
            // no entries
        }

SourceFiles
    buoyancy.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_particleForces_buoyancy_H
#define lsfb_particleForces_buoyancy_H

#include "particleForce.H"

namespace Foam
{
namespace lsfb
{
namespace particleForces
{

class buoyancy
:
    public particleForce
{

public:

    //- Runtime type information
    TypeName("buoyancy");


    // Constructors

        //- Construct from its sub-dictionary
        explicit buoyancy(const dictionary& dict);


    //- Destructor
    virtual ~buoyancy() = default;


    // Member Functions

        //- Hydrostatic: not in the fluid equation of either model
        virtual bool entersFluid(const vansModel) const
        {
            return false;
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
