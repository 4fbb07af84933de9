// Synthetic-series test of steadyStateStatistics.H (the bedStatistics
// monitor's statistics).  References are the known properties of the
// generating process, not the code's formulas:
//   - AR(1) x_i = mu + phi (x_{i-1} - mu) + e_i has the integrated
//     autocorrelation time tau = (1 + phi)/(2 (1 - phi)) (Sokal 1997);
//   - the 95 % interval of the mean must cover mu in ~95 % of seeds;
//   - a trendless series must show |b| <= t(0.975, B - 2) SE(b) in ~95 %
//     of seeds (B batches, less one degree of freedom for the fit);
//   - after a linear ramp that ends at T_r (or a jump at T_r) the MSER
//     truncation must lie near T_r, and the rest must be trendless.
#include "steadyStateStatistics.H"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace ss = Foam::lsfb::steadyState;

static std::vector<double> ar1(std::mt19937_64& rng, std::size_t n, double mu,
                               double phi, double sd)
{
    // stationary start; innovation sd so that var(x) = sd^2
    std::normal_distribution<double> N(0.0, 1.0);
    const double s = sd*std::sqrt(1 - phi*phi);
    std::vector<double> x(n);
    double y = sd*N(rng);
    for (std::size_t i = 0; i < n; ++i)
    {
        y = phi*y + s*N(rng);
        x[i] = mu + y;
    }
    return x;
}

int main()
{
    int failures = 0;
    auto check = [&](bool ok, const char* what, double v, double lo, double hi)
    {
        std::printf("%-58s %10.4f  [%g, %g]  %s\n", what, v, lo, hi, ok ? "ok" : "FAIL");
        if (!ok) ++failures;
    };

    // 1. Integrated autocorrelation time of AR(1), phi = 0.9: tau = 9.5
    {
        std::mt19937_64 rng(1);
        double sum = 0;
        const int seeds = 20;
        for (int k = 0; k < seeds; ++k)
        {
            const auto x = ar1(rng, 20000, 0.0, 0.9, 1.0);
            sum += ss::integratedTime(x, 0, 2000).tau;
        }
        const double tau = sum/seeds;
        check(std::abs(tau/9.5 - 1) < 0.10, "tau_int of AR(1) phi 0.9 (exact 9.5 samples)", tau, 9.5*0.9, 9.5*1.1);
    }

    // 2. Coverage of the 95 % interval: AR(1) phi 0.98 (tau 49.5 samples),
    //    10 batches of 250 samples (5 tau: the shortest batches the monitor
    //    accepts)
    {
        std::mt19937_64 rng(2);
        const int seeds = 4000;
        int covered = 0;
        for (int k = 0; k < seeds; ++k)
        {
            const double mu = 0.55;
            const auto x = ar1(rng, 2500, mu, 0.98, 0.01);
            const ss::estimate e = ss::batchMeans(x, 0, 10);
            if (std::abs(e.mean - mu) <= e.halfWidth95) ++covered;
        }
        const double c = double(covered)/seeds;
        // binomial sd over 4000 seeds: 0.004; batches of 5 tau bias the
        // variance low by ~tau/m, so expect ~0.935
        check(c > 0.92 && c < 0.97, "coverage of the 95 % interval, batches of 5 tau (4000 seeds)", c, 0.92, 0.97);
    }

    // 3. Trend test on trendless AR(1): |b| <= 2 SE(b) in ~95 % of seeds
    {
        std::mt19937_64 rng(3);
        const int seeds = 1000;
        int pass = 0;
        std::vector<double> t(4000);
        for (std::size_t i = 0; i < t.size(); ++i) t[i] = 1e-3*(i + 1);
        for (int k = 0; k < seeds; ++k)
        {
            const auto x = ar1(rng, t.size(), 0.3, 0.95, 0.002);
            const ss::slope s = ss::trend(t, x, 0, 10);
            if (std::abs(s.b) <= ss::t975(8)*s.se) ++pass;
        }
        const double f = double(pass)/seeds;
        check(f > 0.91 && f < 0.985, "trendless AR(1): fraction with |b| <= t(0.975, 8) SE(b)", f, 0.91, 0.985);
    }

    // 4. Onset (MSER on batch means of 50 samples, as the monitor): a bed
    //    height that falls linearly 0.36 -> 0.33 m over [0, 3] s, then AR(1)
    //    noise (sd 1 mm, tau 0.05 s), 8 s at dt 1e-3 s; and one that jumps
    //    at 0.3 s (a packed bed expanding) and then stays: the onset must be
    //    the ramp's end or the jump, and the rest trendless
    for (const int kind : {0, 1})
    {
        std::mt19937_64 rng(4 + kind);
        const double Tr = kind == 0 ? 3.0 : 0.3, dt = 1e-3, tol = 2e-3;
        double earliest = 1e9, latest = -1e9, sum = 0;
        int trendlessAfter = 0;
        const int seeds = 20;
        for (int k = 0; k < seeds; ++k)
        {
            const auto noise = ar1(rng, 8000, 0.0, 0.98, 1e-3);
            std::vector<double> t, H;
            for (std::size_t i = 0; i < noise.size(); ++i)
            {
                const double ti = dt*(i + 1);
                const double h = kind == 0
                    ? (ti < Tr ? 0.36 - 0.01*ti : 0.33)
                    : (ti < Tr ? 0.118 : 0.14);
                t.push_back(ti);
                H.push_back(h + noise[i]);
            }
            const std::size_t i0 = ss::mserTruncation(H, 50);
            const double onset = i0 < t.size() ? t[i0] : 1e9;
            sum += onset;
            earliest = std::min(earliest, onset - Tr);
            latest = std::max(latest, onset - Tr);
            if (ss::trendless(t, H, i0, 10, ss::t975(8), tol)) ++trendlessAfter;
        }
        // never well before the transient's end (0.3 s before the ramp's end
        // it is within 3 mm, three noise sd, of its final value); late at a
        // noise excursion (MSER then drops data: no bias); on average at
        // the end
        const char* what = kind == 0 ? "ramp ending at 3 s" : "jump at 0.3 s";
        char buf[3][120];
        std::snprintf(buf[0], 120, "MSER onset, %s: earliest onset - T_r [s]", what);
        std::snprintf(buf[1], 120, "MSER onset, %s: latest onset - T_r [s]", what);
        std::snprintf(buf[2], 120, "MSER onset, %s: mean onset - T_r [s]", what);
        check(earliest >= -0.3, buf[0], earliest, -0.3, 1.5);
        check(latest <= 1.5, buf[1], latest, -0.3, 1.5);
        check(std::abs(sum/seeds - Tr) <= 0.2, buf[2], sum/seeds - Tr, -0.2, 0.2);
        check(trendlessAfter == seeds, "  ... and the window from it is trendless (seeds)",
              trendlessAfter, seeds, seeds);
    }

    std::printf("%s\n", failures ? "steadyStateSeries: FAILED" : "steadyStateSeries: all passed");
    return failures ? 1 : 0;
}
