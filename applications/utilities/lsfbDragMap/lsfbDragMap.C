/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Application
    lsfbDragMap

Description
    Drag maps as Figs. 13-14 of Ferreira et al. (2023): the ratio
    C_D/C_D^Rong of each drag law to Rong's (eq. 28) on a grid of
    (Re_p/eps, eps), evaluated with the project's own drag classes built
    through their run-time selector (the same code the solver runs).

    At equal eps and slip the drag coefficients' ratio is the ratio of the
    per-particle coefficients beta (f_d = beta (u - v), eq. 20), and it
    depends on eps and Re_p = eps rho_f |u - v| d/mu (eq. 23) only, so the
    map needs no particle or fluid data: the slip is taken as
    |u - v| = (Re_p/eps) mu/(rho_f d) for a reference sphere.

    Writes CSV on stdout (or -output FILE):
        eps, ReOverEps, Re_p, then one column C_D/C_D^Rong per law.

    bin/lsfbPlotDragMap draws the maps and the averages.

    -homogeneousBed: instead of the map, the porosity at which each law
    holds a homogeneous fluidized bed of the given particles at rest at
    each superficial velocity U.  The particle's forces of the solver in
    such a bed (VANS model A or B alike): the drag, the pressure gradient
    (eq. 17) that carries the suspension's buoyant weight,
    -dp/dz = (1 - eps)(rho_p - rho_f) g, buoyancy (eq. 18) and weight, so
        beta(eps, Re_p) U/eps = eps V_p (rho_p - rho_f) g,
        Re_p = rho_f U d/mu (interstitial slip U/eps times eps),
    solved for eps by bisection (the drag falls as eps rises at fixed U).
    The law's own Richardson-Zaki line; where the simulated bed's body is
    homogeneous its porosity is this one.  Writes CSV: U, Re_p, then one
    porosity per law (1: the flow carries the particles away; 0: the
    drag cannot lift a bed at eps 0.36, a packed bed).

Usage
    lsfbDragMap [-eps "0.4 0.95 56"] [-ReOverEps "50 1800 60"]
                [-laws "DiFelice Beetstra Gidaspow:paper"] [-output FILE]
    lsfbDragMap -homogeneousBed "d rho_p" -U "U1 U2 ..."
                [-rhoF 996.78] [-mu 8.352e-4]
                [-laws "Rong DiFelice Beetstra Gidaspow:paper"] [-output FILE]

    -eps         first, last, count (linear)
    -ReOverEps   first, last, count (logarithmic)
    -laws        drag models (model[:form], e.g. Gidaspow:textbook)
    -homogeneousBed  particle diameter [m] and density [kg/m3]
    -U           superficial velocities [m/s]
    -rhoF, -mu   the fluid (default: water of Table 4)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "dragModel.H"
#include "OFstream.H"
#include "DynamicList.H"
#include "mathematicalConstants.H"

#include <cmath>
#include <iostream>
#include <sstream>

using namespace Foam;

namespace
{

List<scalar> readRange(const argList& args, const word& opt, const string& def)
{
    const string s(args.opt<string>(opt, def));
    std::istringstream is(s);
    scalar a, b;
    label n;
    if (!(is >> a >> b >> n) || n < 2)
    {
        FatalErrorInFunction
            << "-" << opt << " '" << s << "': expected 'first last count'"
            << " with count >= 2" << exit(FatalError);
    }
    std::string rest;
    if (is >> rest)
    {
        FatalErrorInFunction
            << "-" << opt << " '" << s << "': unexpected '" << rest << "'"
            << exit(FatalError);
    }
    List<scalar> r(n);
    forAll(r, i)
    {
        r[i] = a + (b - a)*i/(n - 1);
    }
    return r;
}

autoPtr<lsfb::dragModel> makeDrag(const word& law)
{
    dictionary dict;
    const std::string::size_type colon = law.find(':');
    dict.add("model", word(law.substr(0, colon)));
    if (colon != std::string::npos)
    {
        dict.add("form", word(law.substr(colon + 1)));
    }
    return lsfb::dragModel::New(dict);
}

List<scalar> readValues(const argList& args, const word& opt, const label n)
{
    const string s(args.opt<string>(opt));
    std::istringstream is(s);
    DynamicList<scalar> v;
    scalar x;
    while (is >> x)
    {
        v.append(x);
    }
    std::string rest;
    is.clear();
    if ((is >> rest) || v.empty() || (n > 0 && v.size() != n))
    {
        FatalErrorInFunction
            << "-" << opt << " '" << s << "': expected "
            << (n > 0 ? Foam::name(n) : word("one or more")) << " numbers"
            << exit(FatalError);
    }
    for (const scalar y : v)
    {
        if (!(y > 0))
        {
            FatalErrorInFunction
                << "-" << opt << " '" << s << "': values must be > 0"
                << exit(FatalError);
        }
    }
    return List<scalar>(v);
}


//- The drag models of the laws, in order
PtrList<lsfb::dragModel> makeDrags(const wordList& laws)
{
    PtrList<lsfb::dragModel> models(laws.size());
    forAll(laws, k)
    {
        models.set(k, makeDrag(laws[k]).ptr());
    }
    return models;
}


//- The CSV header: the leading columns, then one column per law
void writeHeader(std::ostream& os, const char* first, const wordList& laws)
{
    os  << first;
    for (const word& l : laws)
    {
        os  << ',' << l;
    }
    os  << '\n';
}


//- The drag laws of -laws (default: def), separated by blanks
wordList readLaws(const argList& args, const string& def)
{
    std::istringstream is(args.opt<string>("laws", def));
    wordList laws;
    std::string w;
    while (is >> w)
    {
        laws.append(word(w));
    }
    return laws;
}


//- The porosity at which the law carries a homogeneous bed's buoyant weight:
//  beta(eps, Re) U/eps = eps V_p (rho_p - rho_f) g.  1 where it exceeds it
//  even at eps = 1, 0 where it falls short even at eps = 0.36
scalar homogeneousPorosity
(
    const lsfb::dragModel& law,
    const scalar U,
    const scalar d,
    const scalar rhoP,
    const scalar rhoF,
    const scalar mu
)
{
    const scalar g = 9.81;
    const scalar Vp = constant::mathematical::pi/6*d*d*d;
    const scalar Re = rhoF*U*d/mu;
    auto excess = [&](const scalar e)
    {
        return law.beta(e, Re, d, U/e, rhoF, mu)*U/e - e*Vp*(rhoP - rhoF)*g;
    };
    scalar lo = 0.36, hi = 1.0;
    if (excess(hi) >= 0)
    {
        return 1;
    }
    if (excess(lo) <= 0)
    {
        return 0;
    }
    for (int it = 0; it < 200 && hi - lo > 1e-12; ++it)
    {
        const scalar mid = 0.5*(lo + hi);
        (excess(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "C_D/C_D^Rong of the drag laws on a (Re_p/eps, eps) grid"
        " (Ferreira et al. 2023, Figs. 13-14)"
    );
    argList::noParallel();
    argList::noBanner();
    argList::noCheckProcessorDirectories();
    argList::addOption("eps", "\"first last count\"", "void fractions (linear)");
    argList::addOption
    (
        "ReOverEps", "\"first last count\"", "Re_p/eps (logarithmic)"
    );
    argList::addOption("laws", "\"law ...\"", "drag models (model[:form])");
    argList::addOption("output", "file", "CSV file (default: stdout)");
    argList::addOption
    (
        "homogeneousBed", "\"d rhoP\"",
        "the porosity of a homogeneous bed of these particles per law"
    );
    argList::addOption("U", "\"U1 U2 ...\"", "superficial velocities [m/s]");
    argList::addOption("rhoF", "value", "fluid density (default 996.78)");
    argList::addOption("mu", "value", "fluid viscosity (default 8.352e-4)");

    argList args(argc, argv, false, false, false);

    if (args.found("homogeneousBed"))
    {
        if (!args.found("U"))
        {
            FatalErrorInFunction
                << "-homogeneousBed needs -U \"U1 U2 ...\"" << exit(FatalError);
        }
        for (const word opt : {"eps", "ReOverEps"})
        {
            if (args.found(opt))
            {
                FatalErrorInFunction
                    << "-" << opt << " belongs to the drag map, not to"
                    << " -homogeneousBed" << exit(FatalError);
            }
        }
        const List<scalar> particle(readValues(args, "homogeneousBed", 2));
        const List<scalar> Us(readValues(args, "U", -1));
        const scalar rhoF = args.opt<scalar>("rhoF", 996.78);
        const scalar mu = args.opt<scalar>("mu", 8.352e-4);
        if (!(rhoF > 0) || !(mu > 0) || !(particle[1] > rhoF))
        {
            FatalErrorInFunction
                << "-rhoF, -mu must be > 0 and the particles denser than"
                << " the fluid" << exit(FatalError);
        }
        const wordList laws
        (
            readLaws(args, "Rong DiFelice Beetstra Gidaspow:paper")
        );
        const PtrList<lsfb::dragModel> models(makeDrags(laws));
        std::ostringstream os;
        os.precision(8);
        writeHeader(os, "U,Re_p", laws);
        for (const scalar U : Us)
        {
            os  << U << ',' << rhoF*U*particle[0]/mu;
            forAll(models, k)
            {
                os  << ',' << homogeneousPorosity
                (
                    models[k], U, particle[0], particle[1], rhoF, mu
                );
            }
            os  << '\n';
        }
        if (args.found("output"))
        {
            OFstream file(args.opt<fileName>("output"));
            file << os.str().c_str();
        }
        else
        {
            std::cout << os.str();
        }
        return 0;
    }

    const List<scalar> eps(readRange(args, "eps", "0.4 0.95 56"));
    List<scalar> logRe(readRange(args, "ReOverEps", "50 1800 60"));
    for (const scalar x : {logRe.first(), logRe.last()})
    {
        if (x <= 0)
        {
            FatalErrorInFunction
                << "-ReOverEps: Re_p/eps must be > 0" << exit(FatalError);
        }
    }
    {
        const scalar a = std::log(logRe.first());
        const scalar b = std::log(logRe.last());
        forAll(logRe, i)
        {
            logRe[i] = std::exp(a + (b - a)*i/(logRe.size() - 1));
        }
    }
    for (const scalar e : eps)
    {
        if (e <= 0 || e > 1)
        {
            FatalErrorInFunction
                << "-eps: void fractions must lie in (0, 1], got " << e
                << exit(FatalError);
        }
    }

    const wordList laws(readLaws(args, "DiFelice Beetstra Gidaspow:paper"));

    autoPtr<lsfb::dragModel> rong(makeDrag("Rong"));
    const PtrList<lsfb::dragModel> models(makeDrags(laws));

    autoPtr<OFstream> file;
    if (args.found("output"))
    {
        file.reset(new OFstream(args.opt<fileName>("output")));
    }
    std::ostringstream os;
    os.precision(10);
    writeHeader(os, "eps,ReOverEps,Re_p", laws);

    // A reference sphere: the ratios do not depend on d, rho_f or mu
    const scalar d = 3e-3, rho = 1000, mu = 1e-3;
    for (const scalar e : eps)
    {
        for (const scalar x : logRe)
        {
            const scalar magUr = x*mu/(rho*d);
            const scalar Re = e*x;
            const scalar b0 = rong->beta(e, Re, d, magUr, rho, mu);
            os  << e << ',' << x << ',' << Re;
            forAll(models, k)
            {
                os  << ',' << models[k].beta(e, Re, d, magUr, rho, mu)/b0;
            }
            os  << '\n';
        }
    }

    if (file.valid())
    {
        file() << os.str().c_str();
        std::cerr << "lsfbDragMap: " << eps.size()*logRe.size()
            << " points, " << laws.size() << " laws -> "
            << args.opt<fileName>("output") << '\n';
    }
    else
    {
        std::cout << os.str();
    }
    return 0;
}
