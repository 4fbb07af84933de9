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
        }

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

        //- Shown in the log as lift(<law>)
        virtual word modelName() const;

        //- Lift is part of f'': enters the fluid in both models
        virtual bool entersFluid(const vansModel) const
        {
            return true;
        }
};

} // End namespace lsfb
} // End namespace Foam

#endif
