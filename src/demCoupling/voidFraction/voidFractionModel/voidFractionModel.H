/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Class
    Foam::lsfb::voidFractionModel

Description
    Abstract base of the void-fraction schemes: from the particles (cell,
    centre, volume) to the raw cell void fraction eps_f, before smoothing.

    Selected by couplingProperties/voidFraction/model:

        voidFraction
        {
            model   PCM;
            ...
        }

SourceFiles
    voidFractionModel.C
    voidFractionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef lsfb_voidFractionModel_H
#define lsfb_voidFractionModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace lsfb
{

class voidFractionModel
{
protected:

    //- The voidFraction dictionary
    const dictionary dict_;

public:

    //- Runtime type information
    TypeName("voidFractionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        voidFractionModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        explicit voidFractionModel(const dictionary& dict);


    // Selectors

        //- Select from the entry "model" of couplingProperties/voidFraction
        static autoPtr<voidFractionModel> New(const dictionary& dict);


    //- Destructor
    virtual ~voidFractionModel() = default;


    // Member Functions

        //- Raw void fraction per cell (internal field of eps is set; the
        //  boundary is left to the caller)
        //  \param cells     cell of each particle
        //  \param positions particle centres [m]
        //  \param volumes   particle volumes [m3]
        virtual void compute
        (
            const labelUList& cells,
            const UList<vector>& positions,
            const UList<scalar>& volumes,
            volScalarField& eps
        ) const = 0;
};

} // End namespace lsfb
} // End namespace Foam

#endif
