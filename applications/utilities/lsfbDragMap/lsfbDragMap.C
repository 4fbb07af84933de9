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

Usage
    lsfbDragMap [-eps "0.4 0.95 56"] [-ReOverEps "50 1800 60"]
                [-laws "DiFelice Beetstra Gidaspow:paper"] [-output FILE]

    -eps         first, last, count (linear)
    -ReOverEps   first, last, count (logarithmic)
    -laws        drag models (model[:form], e.g. Gidaspow:textbook)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "dragModel.H"
#include "OFstream.H"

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

    argList args(argc, argv, false, false, false);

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

    wordList laws;
    {
        std::istringstream is
        (
            args.opt<string>("laws", "DiFelice Beetstra Gidaspow:paper")
        );
        std::string w;
        while (is >> w)
        {
            laws.append(word(w));
        }
    }

    autoPtr<lsfb::dragModel> rong(makeDrag("Rong"));
    PtrList<lsfb::dragModel> models(laws.size());
    forAll(laws, k)
    {
        models.set(k, makeDrag(laws[k]).ptr());
    }

    autoPtr<OFstream> file;
    if (args.found("output"))
    {
        file.reset(new OFstream(args.opt<fileName>("output")));
    }
    std::ostringstream os;
    os.precision(10);
    os  << "eps,ReOverEps,Re_p";
    for (const word& l : laws)
    {
        os  << ',' << l;
    }
    os  << '\n';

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
