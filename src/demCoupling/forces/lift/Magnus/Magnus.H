/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::liftModels::Magnus

Description
    Rotational (Magnus) lift of Rubinow and Keller (1961):

        f = C_L (pi/8) d^3 rho_f (W x (u - v)),  W = curl(u)/2 - omega_p

    Optional (the paper neglects it, sec. 2.3.4).

        lift
        {
            model   Magnus;
            CL      1;          // [-] scale of Rubinow-Keller; default 1
        }

SourceFiles
    Magnus.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_liftModels_Magnus_H
#define lsfb_liftModels_Magnus_H

#include "liftModel.H"

namespace Foam
{
namespace lsfb
{
namespace liftModels
{

class Magnus
:
    public liftModel
{
    //- Scale of the Rubinow-Keller coefficient
    scalar CL_;

public:

    //- Runtime type information
    TypeName("Magnus");


    // Constructors

        //- Construct from forces/lift
        explicit Magnus(const dictionary& dict);


    //- Destructor
    virtual ~Magnus() = default;


    // Member Functions

        virtual bool needsVorticity() const
        {
            return true;
        }

        virtual forceSuSp calc
        (
            const particleState& p,
            const fluidData& fluid
        ) const;

        //- Entries of forces/lift
        virtual wordList keywords() const
        {
            return wordList({"model", "reactionFactor", "CL"});
        }

        virtual void writeCoeffs(Ostream& os) const;
};

} // End namespace liftModels
} // End namespace lsfb
} // End namespace Foam

#endif
