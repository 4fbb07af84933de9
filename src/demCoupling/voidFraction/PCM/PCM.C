/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "PCM.H"
#include "addToRunTimeSelectionTable.H"
#include "wallPolyPatch.H"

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
    voidFractionModel(dict),
    wallExclusion_(dict.getOrDefault<bool>("wallExclusion", false)),
    wallArea_()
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
    const fvMesh& mesh = eps.mesh();
    const scalarField& V = mesh.V();

    if (!wallExclusion_)
    {
        // Solid volume per cell first, then 1 - solid/V
        e = 0;
        forAll(cells, i)
        {
            e[cells[i]] += volumes[i];
        }
        e = 1 - e/V;
        return;
    }

    if (!wallArea_.valid())
    {
        wallArea_.reset(new scalarField(mesh.nCells(), Zero));
        scalarField& Aw = wallArea_.ref();
        for (const polyPatch& pp : mesh.boundaryMesh())
        {
            if (isA<wallPolyPatch>(pp))
            {
                const labelUList& fc = pp.faceCells();
                const scalarField magSf(mag(pp.faceAreas()));
                forAll(fc, i)
                {
                    Aw[fc[i]] += magSf[i];
                }
            }
        }
    }
    const scalarField& Aw = wallArea_();

    // Solid fraction of the volume each centre can reach; a wall cell
    // thinner than ~4 radii keeps at least a quarter of its volume
    e = 0;
    forAll(cells, i)
    {
        const label c = cells[i];
        const scalar r = cbrt(0.75*volumes[i]/constant::mathematical::pi);
        e[c] += volumes[i]/max(V[c] - Aw[c]*r, 0.25*V[c]);
    }
    e = 1 - e;
}
