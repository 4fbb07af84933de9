/*---------------------------------------------------------------------------*\
  lsfbDemFoam: an unresolved CFD-DEM solver for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Application
    lsfbMeshQuality

Description
    Rates a mesh for unresolved CFD-DEM against particle diameters: the
    characteristic cell length S_c = V_c^(1/3) (Ferreira et al. 2023, eq. 39)
    over the particle diameter d_p, whose distribution the paper shows in
    Fig. 3. Unresolved coupling needs S_c/d_p well above 1; the paper's
    column mesh gives about 2.7 (alumina) and 3.1 (alginate).

    For each diameter it reports min, max, mean and volume-weighted mean of
    S_c/d_p and the fraction of cells below 3, and writes
      - the cell field ScOverDp_<name> in the time folder (foamToVTK turns it
        into VTK),
      - postProcessing/lsfbMeshQuality/<name>/histogram.csv (bin edges, count,
        fraction) and cells.csv (cell centre and S_c/d_p, for maps),
      - postProcessing/lsfbMeshQuality/summary.csv.
    bin/lsfbPlotMeshQuality turns the CSV files into PNG.

    Diameters come from -diameter (one, named dp) or from the dictionary
    constant/meshQualityProperties:
        diameters { alumina 3.09e-3; alginate 2.66e-3; }

Usage
    lsfbMeshQuality [-diameter d] [-bins N] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "OFstream.H"
#include "ListListOps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- Write one row of comma-separated values
template<class... Args>
void writeRow(Foam::OFstream& os, const Args&... args)
{
    int n = 0;
    (void)std::initializer_list<int>{((os << (n++ ? "," : "") << args), 0)...};
    os << Foam::nl;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Distribution of S_c/d_p = V_c^(1/3)/d_p (Ferreira et al. 2023,"
        " eq. 39, Fig. 3) for unresolved CFD-DEM"
    );
    argList::addOption
    (
        "diameter", "d", "particle diameter [m] (else constant/"
        "meshQualityProperties 'diameters')"
    );
    argList::addOption("bins", "N", "histogram bins (default 20)");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    DynamicList<word> names;
    DynamicList<scalar> diameters;

    scalar dArg = 0;
    if (args.readIfPresent("diameter", dArg))
    {
        if (dArg <= 0)
        {
            FatalErrorInFunction
                << "-diameter " << dArg << " must be positive [m]"
                << exit(FatalError);
        }
        names.append("dp");
        diameters.append(dArg);
    }
    else
    {
        IOdictionary props
        (
            IOobject
            (
                "meshQualityProperties",
                runTime.constant(),
                mesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE
            )
        );
        const dictionary& dDict = props.subDict("diameters");
        for (const entry& e : dDict)
        {
            const scalar d = readScalar(e.stream());
            if (d <= 0)
            {
                FatalIOErrorInFunction(dDict)
                    << "diameter of '" << e.keyword() << "' = " << d
                    << " must be positive [m]" << exit(FatalIOError);
            }
            names.append(e.keyword());
            diameters.append(d);
        }
        if (names.empty())
        {
            FatalIOErrorInFunction(dDict)
                << "no entries in 'diameters'; give e.g. alumina 3.09e-3;"
                << exit(FatalIOError);
        }
    }

    const label nBins = args.lookupOrDefault<label>("bins", 20);
    if (nBins < 1)
    {
        FatalErrorInFunction
            << "-bins " << nBins << " must be >= 1" << exit(FatalError);
    }

    // Characteristic cell length, eq. (39)
    const scalarField Sc(cbrt(mesh.V().field()));
    const label nCellsTotal = returnReduce(mesh.nCells(), sumOp<label>());
    const scalar Vtotal = gSum(mesh.V().field());

    const fileName outDir
    (
        runTime.globalPath()/"postProcessing"/"lsfbMeshQuality"
    );
    autoPtr<OFstream> summaryPtr;
    if (Pstream::master())
    {
        mkDir(outDir);
        summaryPtr.reset(new OFstream(outDir/"summary.csv"));
        writeRow
        (
            summaryPtr(), "name", "dp", "nCells", "min", "max", "mean",
            "volumeWeightedMean", "fractionBelow3"
        );
    }

    Info<< "Mesh: " << nCellsTotal << " cells, volume " << Vtotal
        << " m3" << nl << endl;

    forAll(names, k)
    {
        const word& name = names[k];
        const scalar dp = diameters[k];
        const scalarField ratio(Sc/dp);

        const scalar rMin = gMin(ratio);
        const scalar rMax = gMax(ratio);
        const scalar rMean = gSum(ratio)/nCellsTotal;
        const scalar rMeanV = gSum(ratio*mesh.V().field())/Vtotal;
        label nBelow3 = 0;
        for (const scalar r : ratio)
        {
            if (r < 3) ++nBelow3;
        }
        reduce(nBelow3, sumOp<label>());
        const scalar fBelow3 = scalar(nBelow3)/nCellsTotal;

        // Histogram over [rMin, rMax]
        const scalar width = max(rMax - rMin, SMALL)/nBins;
        labelList counts(nBins, Zero);
        for (const scalar r : ratio)
        {
            counts[min(label((r - rMin)/width), nBins - 1)]++;
        }
        Pstream::listCombineGather(counts, plusEqOp<label>());

        Info<< "S_c/d_p for " << name << " (d_p = " << dp << " m):" << nl
            << "    min " << rMin << "  max " << rMax
            << "  mean " << rMean << "  volume-weighted mean " << rMeanV
            << nl
            << "    fraction of cells with S_c/d_p < 3: " << fBelow3 << nl
            << endl;

        // Cell field for VTK
        volScalarField field
        (
            IOobject
            (
                "ScOverDp_" + name,
                runTime.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensionedScalar(dimless, Zero),
            zeroGradientFvPatchScalarField::typeName
        );
        field.primitiveFieldRef() = ratio;
        field.correctBoundaryConditions();
        field.write();

        // Cell centres and values, gathered on the master
        List<pointField> allC(Pstream::nProcs());
        List<scalarField> allR(Pstream::nProcs());
        allC[Pstream::myProcNo()] = mesh.C().primitiveField();
        allR[Pstream::myProcNo()] = ratio;
        Pstream::gatherList(allC);
        Pstream::gatherList(allR);

        if (Pstream::master())
        {
            const fileName dir(outDir/name);
            mkDir(dir);
            OFstream hist(dir/"histogram.csv");
            writeRow(hist, "binLow", "binHigh", "count", "fraction");
            forAll(counts, b)
            {
                writeRow
                (
                    hist, rMin + b*width, rMin + (b + 1)*width, counts[b],
                    scalar(counts[b])/nCellsTotal
                );
            }
            OFstream cells(dir/"cells.csv");
            writeRow(cells, "x", "y", "z", "ScOverDp");
            forAll(allC, proci)
            {
                forAll(allC[proci], i)
                {
                    const point& c = allC[proci][i];
                    writeRow(cells, c.x(), c.y(), c.z(), allR[proci][i]);
                }
            }
            writeRow
            (
                summaryPtr(), name, dp, nCellsTotal, rMin, rMax, rMean,
                rMeanV, fBelow3
            );
        }
    }

    Info<< "Wrote " << outDir << nl << "End" << nl << endl;
    return 0;
}


// ************************************************************************* //
