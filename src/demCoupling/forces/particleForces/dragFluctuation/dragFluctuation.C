/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
\*---------------------------------------------------------------------------*/

#include "dragFluctuation.H"
#include "addToRunTimeSelectionTable.H"

#include "dem/Rng.hpp"

#include <cmath>

namespace Foam
{
namespace lsfb
{
namespace particleForces
{
    defineTypeNameAndDebug(dragFluctuation, 0);
    addToRunTimeSelectionTable(particleForce, dragFluctuation, dictionary);
}
}
}


namespace
{

// A uniform number in (0, 1) from a key (SplitMix64, as libdem's insertion)
inline double uniform(std::uint64_t key)
{
    return (double(dem::splitMix64(key) >> 11) + 0.5)*(1.0/9007199254740992.0);
}

inline std::uint64_t key
(
    std::uint64_t seed,
    std::int64_t id,
    std::uint64_t a,
    std::int64_t b
)
{
    std::uint64_t k = dem::splitMix64(seed);
    k = dem::splitMix64(k ^ std::uint64_t(id));
    k = dem::splitMix64(k ^ a);
    return k ^ std::uint64_t(b);
}

} // End anonymous namespace


Foam::lsfb::particleForces::dragFluctuation::dragFluctuation
(
    const dictionary& dict
)
:
    particleForce(dict),
    intensity_(dict.get<scalar>("intensity")),
    timeScale_(dict.get<scalar>("timeScale")),
    seed_(std::uint64_t(dict.getOrDefault<label>("seed", 0)))
{
    if (!(intensity_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "intensity " << intensity_ << " must be > 0 (the standard"
            << " deviation of each force component over the mean drag)"
            << exit(FatalIOError);
    }
    if (!(timeScale_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "timeScale " << timeScale_ << " must be > 0 s (the force's"
            << " integral time scale)" << exit(FatalIOError);
    }
}


Foam::vector Foam::lsfb::particleForces::dragFluctuation::normalVector
(
    const std::uint64_t seed,
    const std::int64_t id,
    const scalar t,
    const scalar T
)
{
    // Windows of 2 T: a value held over a window of length h with a random
    // phase has the triangular autocorrelation 1 - |s|/h, whose integral
    // over s > 0 is h/2 = T
    const double phase = uniform(key(seed, id, 7, 0));
    const std::int64_t w = std::int64_t(std::floor(t/(2*T) + phase));

    vector n;
    for (direction c = 0; c < 3; ++c)
    {
        // Box-Muller from two uniforms of this particle, component, window
        const double u1 = uniform(key(seed, id, 2*c + 1, w));
        const double u2 = uniform(key(seed, id, 2*c + 2, w));
        n[c] = dem::boxMuller(u1, u2);
    }
    return n;
}


Foam::vector Foam::lsfb::particleForces::dragFluctuation::force
(
    const scalar intensity,
    const scalar T,
    const std::uint64_t seed,
    const std::int64_t id,
    const scalar t,
    const scalar beta,
    const scalar magUr
)
{
    return intensity*beta*magUr*normalVector(seed, id, t, T);
}


Foam::lsfb::forceSuSp Foam::lsfb::particleForces::dragFluctuation::calc
(
    const particleState& p,
    const fluidData& fluid
) const
{
    return forceSuSp
    (
        force
        (
            intensity_, timeScale_, seed_, p.id, fluid.time, p.beta,
            p.magUr
        ),
        0
    );
}


void Foam::lsfb::particleForces::dragFluctuation::writeCoeffs
(
    Ostream& os
) const
{
    os  << "random force, each component with sigma = " << intensity_
        << " beta |u - v| (the drag law's mean drag), integral time scale "
        << timeScale_ << " s, seed " << label(seed_)
        << " (a force-Langevin-type drag scatter)";
}
