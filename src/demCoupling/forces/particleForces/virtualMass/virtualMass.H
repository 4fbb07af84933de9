/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::particleForces::virtualMass

Description
    Added (virtual) mass force, explicit, with the particle acceleration
    lagged by one coupling step:

        f = Cvm rho_f V_p (Du/Dt - (v - v_old)/dt_CFD)

    Optional (the paper neglects it, sec. 2.2).  Part of f'' (enters the
    fluid in both models).  Needs DU/Dt.

    Sub-dictionary (couplingProperties/forces):

        virtualMass
        {
            Cvm     0.5;    // [-] default 0.5 (sphere)
        }

SourceFiles
    virtualMass.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_particleForces_virtualMass_H
#define lsfb_particleForces_virtualMass_H

#include "particleForce.H"

namespace Foam
{
namespace lsfb
{
namespace particleForces
{

class virtualMass
:
    public particleForce
{

    //- Coefficient [-]
    scalar Cvm_;

public:

    //- Runtime type information
    TypeName("virtualMass");


    // Constructors

        //- Construct from its sub-dictionary
        explicit virtualMass(const dictionary& dict);


    //- Destructor
    virtual ~virtualMass() = default;


    // Member Functions

        virtual bool needsDUDt() const
        {
            return true;
        }

        //- Part of f''
        //- Entries of forces/virtualMass
        virtual wordList keywords() const
        {
            return wordList({"Cvm"});
        }

        virtual bool entersFluid(const vansModel) const
        {
            return true;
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
