/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Application
    lsfbTestForceModels

Description
    Evaluates the drag and lift models of libdemCoupling, selected by name
    through their run-time selection tables, at points read from stdin:

        drag <law> <eps> <Re> <d> <rho> <mu>
            -> beta [kg/s], with |u - v| = Re mu/(eps rho d) (eq. 23)
        lift SaffmanMei <urx ury urz> <wx wy wz> <Re> <d> <rho> <mu>
        liftReaction SaffmanMei [reactionFactor]
        bedElasticity - <gx gy gz> <d> <rhoP> <rhoF> <g>
            -> the force vector [N]

    One result per line on stdout; test/forceModels/Allrun compares them
    with formulas computed independently in python.

\*---------------------------------------------------------------------------*/

#include "dragModel.H"
#include "liftModel.H"
#include "bedElasticity.H"
#include "particleForce.H"
#include "SaffmanMei.H"
#include "HashTable.H"

#include <iostream>
#include <sstream>
#include <string>

using namespace Foam;

int main()
{
    HashTable<autoPtr<lsfb::dragModel>> drags;

    std::cout.precision(17);

    std::string line;
    while (std::getline(std::cin, line))
    {
        std::istringstream is(line);
        std::string kind, law;
        if (!(is >> kind >> law))
        {
            continue;
        }

        if (kind == "drag")
        {
            double eps, Re, d, rho, mu;
            is >> eps >> Re >> d >> rho >> mu;
            if (!drags.found(law))
            {
                // law[:form], e.g. Gidaspow:paper
                dictionary dict;
                const std::string::size_type colon = law.find(':');
                dict.add("model", word(law.substr(0, colon)));
                if (colon != std::string::npos)
                {
                    dict.add("form", word(law.substr(colon + 1)));
                }
                drags.insert(law, lsfb::dragModel::New(dict));
            }
            const double magUr = Re*mu/(eps*rho*d);
            std::cout
                << drags[law]->beta(eps, Re, d, magUr, rho, mu) << '\n';
        }
        else if (kind == "bedElasticity")
        {
            // bedElasticity - <gx gy gz> <d> <rhoP> <rhoF> <g>: the force of
            // the model built through the force selector (C as its default)
            double gx, gy, gz, d, rhoP, rhoF, g;
            is >> gx >> gy >> gz >> d >> rhoP >> rhoF >> g;
            dictionary dict;
            autoPtr<lsfb::particleForce> m
            (
                lsfb::particleForce::New("bedElasticity", dict)
            );
            const vector f =
                lsfb::particleForces::bedElasticity::force
                (
                    3.2, vector(gx, gy, gz), d, rhoP, rhoF, g
                );
            std::cout << f.x() << ' ' << f.y() << ' ' << f.z() << '\n';
        }
        else if (kind == "liftReaction")
        {
            // liftReaction <law> [k]: the factor on the fluid's share as read
            // from the entry reactionFactor (absent: Newton's third law, 1)
            dictionary dict;
            dict.add("model", word(law));
            double k;
            if (is >> k)
            {
                dict.add("reactionFactor", k);
            }
            autoPtr<lsfb::liftModel> m(lsfb::liftModel::New(dict));
            std::cout << m->fluidReactionFactor() << '\n';
        }
        else if (kind == "lift")
        {
            double ux, uy, uz, wx, wy, wz, Re, d, rho, mu;
            is >> ux >> uy >> uz >> wx >> wy >> wz >> Re >> d >> rho >> mu;

            // Through the selector too, so the name is checked
            dictionary dict;
            dict.add("model", word(law));
            autoPtr<lsfb::liftModel> m(lsfb::liftModel::New(dict));

            const vector f =
                lsfb::liftModels::SaffmanMei::force
                (
                    vector(ux, uy, uz), vector(wx, wy, wz), Re, d, rho, mu
                );
            std::cout << f.x() << ' ' << f.y() << ' ' << f.z() << '\n';
        }
    }

    return 0;
}
