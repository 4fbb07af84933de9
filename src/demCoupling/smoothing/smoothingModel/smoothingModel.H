/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::smoothingModel

Description
    Abstract base of the void-fraction smoothing, selected by
    couplingProperties/voidFraction/smoothing/model (none | implicitDiffusion).

SourceFiles
    smoothingModel.C
    smoothingModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_smoothingModel_H
#define lsfb_smoothingModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "labelList.H"

namespace Foam
{
namespace lsfb
{

class smoothingModel
{
protected:

    //- The smoothing dictionary
    const dictionary dict_;

public:

    //- Runtime type information
    TypeName("smoothingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        smoothingModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        explicit smoothingModel(const dictionary& dict);


    // Selectors

        //- Select from the entry "model" of voidFraction/smoothing
        static autoPtr<smoothingModel> New(const dictionary& dict);


    //- Destructor
    virtual ~smoothingModel() = default;


    // Member Functions

        //- Smooth eps in place (boundary values are corrected)
        virtual void smooth(volScalarField& eps) const = 0;

        //- Smooth a per-volume source field with the same operator
        //  (internal values only; the integral over the mesh is kept)
        virtual void smooth(volVectorField& f) const = 0;

        //- Does smoothing change anything?
        virtual bool active() const = 0;

        //- Internal faces on particle-only barrier planes (none by default)
        virtual const labelList& barrierFaces(const fvMesh&) const
        {
            return labelList::null();
        }

        //- For the start-up log
        virtual void writeCoeffs(Ostream& os) const = 0;
};

} // End namespace lsfb
} // End namespace Foam

#endif
