/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::liftModel

Description
    Abstract base of the lift laws (part of f'' in eqs. 9, 13, 15: their
    reaction enters the fluid in both VANS models).  Explicit forces.

    Selected by couplingProperties/forces/lift/model:

        lift
        {
            model   SaffmanMei;     // SaffmanMei | Magnus
            reactionFactor  1;      // optional, default 1 (see below)
        }

    Several lifts add up: each under its own entry of forces, 'lift' or a
    name ending in 'Lift', e.g. the shear lift and the rotational one:

        lift            { model SaffmanMei; }
        rotationLift    { model Magnus; }

    reactionFactor scales the lift's reaction on the fluid only (the particle
    always feels the law's force).  1 is Newton's third law.  The paper's code
    (Lethe's VANS assemblers of 2022, read for comparison) added the lift, in
    newtons, to a fluid momentum equation written per unit mass (kinematic
    pressure), so its fluid felt rho_f = 996.78 times the reaction; the fluid
    then carries a radial force of the order of the bed's weight, whose
    pressure pushes the particles towards the faster fluid.  reactionFactor
    996.78 mimics that: a diagnostic of the paper's results, not physics.

SourceFiles
    liftModel.C
    liftModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_liftModel_H
#define lsfb_liftModel_H

#include "particleForce.H"

namespace Foam
{
namespace lsfb
{

class liftModel
:
    public particleForce
{
    // Private Data

        //- The entry of forces it was read from (lift, rotationLift, ...)
        const word entryName_;

        //- Factor on the reaction in the fluid (entry reactionFactor)
        const scalar reactionFactor_;

public:

    //- Runtime type information
    TypeName("liftModel");

    // Declare run-time constructor selection table
    declareRunTimeSelectionTable
    (
        autoPtr,
        liftModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        //- Construct from forces/lift
        explicit liftModel(const dictionary& dict);


    // Selectors

        //- Select from the entry "model" of dict (forces/lift)
        static autoPtr<liftModel> New(const dictionary& dict);


    //- Destructor
    virtual ~liftModel() = default;


    // Member Functions

        //- Shown in the log as <entry>(<law>): lift(SaffmanMei)
        virtual word modelName() const;

        //- Entries of forces/lift
        virtual wordList keywords() const
        {
            return wordList({"model", "reactionFactor"});
        }

        //- Lift is part of f'': enters the fluid in both models
        virtual bool entersFluid(const vansModel) const
        {
            return true;
        }

        //- The entry reactionFactor (1 unless the case says otherwise)
        virtual scalar fluidReactionFactor() const
        {
            return reactionFactor_;
        }
};

} // End namespace lsfb
} // End namespace Foam

#endif
