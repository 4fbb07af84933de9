/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "PCM.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace lsfb
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(PCM, 0);
    addToRunTimeSelectionTable(voidFractionModel, PCM, dictionary);
}
}
}


Foam::lsfb::voidFractionModels::PCM::PCM(const dictionary& dict)
:
    voidFractionModel(dict)
{}


void Foam::lsfb::voidFractionModels::PCM::compute
(
    const labelUList& cells,
    const UList<vector>&,
    const UList<scalar>& volumes,
    volScalarField& eps
) const
{
    scalarField& e = eps.primitiveFieldRef();
    const scalarField& V = eps.mesh().V();

    // Solid volume per cell first, then 1 - solid/V
    e = 0;
    forAll(cells, i)
    {
        e[cells[i]] += volumes[i];
    }
    e = 1 - e/V;
}
