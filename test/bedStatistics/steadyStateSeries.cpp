// Synthetic-series test of steadyStateStatistics.H (the bedStatistics
// monitor's statistics).  References are the known properties of the
// generating process, not the code's formulas:
//   - AR(1) x_i = mu + phi (x_{i-1} - mu) + e_i has the integrated
//     autocorrelation time tau = (1 + phi)/(2 (1 - phi)) (Sokal 1997);
//   - the 95 % interval of the mean must cover mu in ~95 % of seeds;
//   - a trendless series must show |b| <= t(0.975, B - 2) SE(b) in ~95 %
//     of seeds (B batches, less one degree of freedom for the fit);
//   - after a linear ramp that ends at T_r (or a jump at T_r) the MSER
//     truncation must lie near T_r, and the rest must be trendless;
//   - checked as the series grows (as the monitor does, every 50 samples),
//     the onset of a steady series stays in place: it is not lost to a run
//     of close batch means at the end;
//   - after a long linear settling (20 s) the onset is found within 1.4 T_r
//     (the first pass alone needs 2 T_r) and never accepted well before
//     the settling ends;
//   - where the batches are too short for batch means (2 tau), the
//     correlation-time estimate takes over and its 95 % interval covers mu
//     in ~95 % of the seeds it accepts;
//   - a slow drift below the tolerance is bounded by the spread, one above
//     it is not;
//   - on a series stationary from its start (a seeded run) the onset, once
//     accepted and kept, seldom moves later, and a drift still undoes it; on
//     a bed that creeps within the tolerance the kept onset is not used;
//   - a series with NaN has no answer and raises no floating-point trap;
//   - the convergence verdict: a window whose standard errors are all
//     small is refused where one quantity ramps by several tolerances
//     across it (a porosity that creeps, a plume that grows), and accepted
//     where everything only fluctuates.
#include "steadyStateStatistics.H"

#include <cfenv>
#include <cmath>
#include <initializer_list>
#include <cstdio>
#include <random>
#include <string>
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

// The six series of bed.dat as the monitor had them at its n-th sample
struct seriesPrefix
{
    std::vector<double> v[6];
    seriesPrefix(std::initializer_list<const std::vector<double>*> x, const std::size_t n)
    {
        int k = 0;
        for (const std::vector<double>* y : x) v[k++].assign(y->begin(), y->begin() + n);
    }
    ss::bedSeries series() const { return {&v[0], &v[1], &v[2], &v[3], &v[4], &v[5]}; }
};

// A monitor record sampled every dt from dt on: the bed height height(t) plus the noise,
// eq. 36 from the same particles (0.44 solid in 0.32 m), the other series constant
struct heightRecord
{
    std::vector<double> t, H, eH, eS, dP, pl;
    template<class Height>
    heightRecord(const std::vector<double>& noise, const double dt, Height height)
    :
        t(noise.size()), H(noise.size()), eH(noise.size()), eS(noise.size(), 0.55),
        dP(noise.size(), 3600.0), pl(noise.size(), 1e-3)
    {
        for (std::size_t i = 0; i < noise.size(); ++i)
        {
            t[i] = dt*(i + 1);
            H[i] = height(t[i]) + noise[i];
            eH[i] = 1 - 0.44*0.32/H[i];
        }
    }
};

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

    // 5. Onset checked as the series grows: a bed height that relaxes over
    //    0.3 s, then AR(1) (phi 0.98), 3-10 s at dt 2e-3 s, checked every 50
    //    samples.  An onset later than half of the series, or none, is lost
    //    (the transient ended at 0.3 s).  Seeking the MSER minimum over the
    //    whole series lost it at ~10 % of the checks and in most seeds;
    //    over the first half, at < 1 %.
    {
        std::mt19937_64 rng(11);
        const int seeds = 200;
        int lost = 0, checks = 0;
        for (int k = 0; k < seeds; ++k)
        {
            auto x = ar1(rng, 5000, 0.0, 0.98, 1e-4);
            for (std::size_t i = 0; i < 150; ++i) x[i] += 0.02*(1 - i/150.0);
            for (std::size_t n = 1500; n <= x.size(); n += 50)
            {
                const std::vector<double> y(x.begin(), x.begin() + n);
                const std::size_t i0 = ss::mserTruncation(y, 50);
                if (i0 >= n || i0 > n/2) ++lost;
                ++checks;
            }
        }
        const double f = double(lost)/checks;
        check(f < 0.02, "onset lost at a check as the series grows (fraction)", f, 0, 0.02);
    }

    // 5b. A long settling, as the alginate bed from its expanded start: the
    //     height falls linearly by 7.5 cm over T_r = 20 s (3.75 mm/s), then
    //     AR(1) noise (sd 1 mm, phi 0.98), dt 2e-3 s, checked every 50
    //     samples from 10 s to 30 s as the monitor does (onset by MSER, a
    //     window of at least minAverage, the campaign's 2 s, and no trend
    //     in it: 5 batches, tolerance 5.5 mm, 0.003 of eq. 36 in this bed).
    //     An onset so accepted must never lie before T_r - 1.5 s (where the
    //     ramp is one tolerance above its end: such an onset biases the mean
    //     by a fraction of it); it must be found by 1.4 T_r = 28 s in every
    //     seed, where the first pass alone (which needs a series of ~2 T_r)
    //     finds one in few seeds.
    {
        std::mt19937_64 rng(21);
        const int seeds = 50;
        const double dt = 2e-3, Tr = 20.0, tol = 5.5e-3;
        int foundBy28 = 0, firstPass = 0;
        double latestFound = 0, earliestOnset = 1e9;
        for (int k = 0; k < seeds; ++k)
        {
            const auto noise = ar1(rng, 15000, 0.0, 0.98, 1e-3);
            std::vector<double> t(noise.size()), H(noise.size());
            for (std::size_t i = 0; i < noise.size(); ++i)
            {
                t[i] = dt*(i + 1);
                H[i] = (t[i] < Tr ? 0.545 - 3.75e-3*t[i] : 0.47) + noise[i];
            }
            double found = -1;
            bool byFirst = false;
            for (std::size_t n = 5000; n <= t.size(); n += 50)
            {
                const std::vector<double> tn(t.begin(), t.begin() + n);
                const std::vector<double> Hn(H.begin(), H.begin() + n);
                if (!byFirst && tn[n - 1] <= 1.4*Tr && ss::mserTruncation(Hn, 50, 0) < n)
                {
                    byFirst = true;
                    ++firstPass;
                }
                const std::size_t i0 = ss::onsetCandidate(Hn, 50);
                if (i0 >= n || tn[n - 1] - tn[i0] < 2.0) continue;
                if (!ss::trendless(tn, Hn, i0, 5, ss::t975(3), tol)) continue;
                earliestOnset = std::min(earliestOnset, tn[i0]);
                if (found < 0) found = tn[n - 1];
            }
            if (found > 0 && found <= 1.4*Tr) ++foundBy28;
            latestFound = std::max(latestFound, found < 0 ? 1e9 : found);
        }
        check(earliestOnset >= Tr - 1.5, "long settling: earliest accepted onset [s]", earliestOnset,
              Tr - 1.5, 1e9);
        check(foundBy28 == seeds, "long settling: seeds with an onset by 1.4 T_r", foundBy28,
              seeds, seeds);
        check(latestFound <= 1.4*Tr, "  ... the latest first finding [s]", latestFound, 0, 1.4*Tr);
        check(firstPass <= seeds/5, "  ... seeds where the first pass alone finds one by then",
              firstPass, 0, seeds/5);
    }

    // 5c. A nearly frozen bed (alginate at 3 L/min): the height creeps by
    //     0.01 mm/s with AR(1) noise of sd 1 um, far below the tolerance
    //     (2.2 mm) and below the creep itself: MSER's minimum stays at the
    //     boundary of its search, so the series' middle is the candidate,
    //     accepted by the trend test against the tolerance, at 20 s.
    {
        std::mt19937_64 rng(33);
        const double dt = 2e-3, tol = 2.2e-3;
        const auto noise = ar1(rng, 10000, 0.0, 0.98, 1e-6);
        std::vector<double> t(noise.size()), H(noise.size());
        for (std::size_t i = 0; i < noise.size(); ++i)
        {
            t[i] = dt*(i + 1);
            H[i] = 0.32 + 1e-5*t[i] + noise[i];
        }
        const std::size_t n = t.size();
        const bool mserNone = ss::mserTruncation(H, 50) >= n;
        const std::size_t i0 = ss::onsetCandidate(H, 50);
        const bool accepted = i0 < n && ss::trendless(t, H, i0, 5, ss::t975(3), tol);
        check(mserNone, "frozen creep: MSER alone finds no onset (1: none)", mserNone ? 1 : 0, 1, 1);
        check(accepted, "frozen creep: the middle accepted as onset [s]", accepted ? t[i0] : -1,
              9.9, 10.1);
    }

    // 5d. A run seeded from a converged state (the paper-settings checks): the
    //     bed height stationary from the first sample (AR(1), phi 0.98, sd
    //     0.3 mm, far inside the tolerance of 5.5 mm), 0-12 s at dt 2e-3 s,
    //     tested by monitorTest every 50 samples as the monitor does, the
    //     previous test's onset kept.  Once accepted the onset must seldom move
    //     later (each later move restarts the window the batches count): at
    //     most a third as often as MSER's own candidate without the kept onset
    //     (which must move later in some seeds); the kept onset is never
    //     steady where the candidate alone is not; and a drift that starts at
    //     12 s (the height falling 2 mm/s for 4 s, eq. 36 with it: 3.6
    //     tolerances) holds back the answer at 16 s, with the kept onset's
    //     long window as without it.
    {
        std::mt19937_64 rng(41);
        const int seeds = 20;
        const double dt = 2e-3;
        ss::monitorSettings c;
        c.batches = 5;
        c.tolPorosity = 0.003;
        int keptLater = 0, candidateLater = 0, drifted = 0, driftedFree = 0, neverSteady = 0,
            morePermissive = 0, keptSlower = 0;
        double saved = 0;
        for (int k = 0; k < seeds; ++k)
        {
            const auto noise = ar1(rng, 8000, 0.0, 0.98, 3e-4);
            std::vector<double> t(noise.size()), H(noise.size()), eH(noise.size(), 0.56),
                eS(noise.size(), 0.55), dP(noise.size(), 3600.0), pl(noise.size(), 1e-3);
            for (std::size_t i = 0; i < noise.size(); ++i)
            {
                t[i] = dt*(i + 1);
                H[i] = 0.32 - (t[i] > 12 ? 2e-3*(t[i] - 12) : 0) + noise[i];
                eH[i] = 1 - 0.44*0.32/H[i];         // eq. 36: the same particles in H
            }
            std::size_t kept = std::size_t(-1), free = std::size_t(-1);
            bool steadyOnce = false;
            double convergedKept = 1e9, convergedFree = 1e9;
            for (std::size_t n = 50; n <= t.size(); n += 50)
            {
                const seriesPrefix p({&t, &H, &eH, &eS, &dP, &pl}, n);
                const ss::bedSeries b = p.series();
                const std::vector<double>& tn = p.v[0];
                const ss::monitorState st = ss::monitorTest(b, c, 0.1, dt, kept);
                const ss::monitorState sf = ss::monitorTest(b, c, 0.1, dt);
                if (tn.back() <= 12)
                {
                    if (st.steady && kept < n && st.onset > kept) ++keptLater;
                    if (sf.steady && free < n && sf.onset > free) ++candidateLater;
                    steadyOnce = steadyOnce || st.steady;
                    if (st.averaging && st.v.converged) convergedKept = std::min(convergedKept, tn.back());
                    if (sf.averaging && sf.v.converged) convergedFree = std::min(convergedFree, tn.back());
                }
                kept = st.steady ? st.onset : std::size_t(-1);
                free = sf.steady ? sf.onset : std::size_t(-1);
                if (n == t.size() && !(st.averaging && st.v.converged)) ++drifted;
                if (n == t.size() && !(sf.averaging && sf.v.converged)) ++driftedFree;
                if (sf.steady < st.steady) ++morePermissive;
            }
            if (!steadyOnce) ++neverSteady;
            if (convergedKept > convergedFree) ++keptSlower;
            saved += std::min(convergedFree, 12.0) - std::min(convergedKept, 12.0);
        }
        // (the kept onset is dropped where its window fails the t test alone, ~5 % of
        // the tests of a trendless series; the candidate alone moves later more often)
        check(keptLater <= candidateLater/3, "seeded steady series: tests where the kept onset moved later",
              keptLater, 0, candidateLater/3);
        check(candidateLater > 0, "  ... where MSER's candidate alone moved later (> 0)",
              candidateLater, 1, 1e9);
        check(neverSteady == 0, "  ... seeds never steady by 12 s", neverSteady, 0, 0);
        check(morePermissive == 0, "  ... tests steady with the kept onset, not without it",
              morePermissive, 0, 0);
        check(keptSlower == 0, "  ... seeds converged later with the kept onset", keptSlower, 0, 0);
        std::printf("    (converged %.2f s earlier on average with the kept onset)\n", saved/seeds);
        check(drifted == seeds, "  ... drift from 12 s: seeds not converged at 16 s",
              drifted, seeds, seeds);
        check(driftedFree == seeds, "  ... the same without the kept onset", driftedFree, seeds,
              seeds);
    }

    // 5e. A bed that creeps within the tolerance (alginate with Di Felice's drag
    //     at 5 L/min: the height rising 0.3 mm/s for 15 s, 4.5 mm against a
    //     tolerance of 3.9 mm, noise sd 30 um): the creep is significant, so
    //     the kept onset must not be used, and the answer come no earlier than
    //     with the candidate alone (the kept window 1-6 s would have stopped
    //     0.0024 below where the bed went).
    {
        std::mt19937_64 rng(43);
        const int seeds = 10;
        const double dt = 2e-3;
        ss::monitorSettings c;
        c.batches = 5;
        int earlier = 0, keptUsed = 0;
        for (int k = 0; k < seeds; ++k)
        {
            const auto noise = ar1(rng, 7500, 0.0, 0.98, 3e-5);
            std::vector<double> t(noise.size()), H(noise.size()), eH(noise.size()),
                eS(noise.size()), dP(noise.size(), 42.8), pl(noise.size(), 1e-4);
            for (std::size_t i = 0; i < noise.size(); ++i)
            {
                t[i] = dt*(i + 1);
                H[i] = 0.416 + 3e-4*t[i] + noise[i];
                eH[i] = 1 - 0.325*0.416/H[i];
                eS[i] = eH[i] - 0.0012;
            }
            std::size_t kept = std::size_t(-1);
            double convergedKept = 1e9, convergedFree = 1e9;
            for (std::size_t n = 50; n <= t.size(); n += 50)
            {
                const seriesPrefix p({&t, &H, &eH, &eS, &dP, &pl}, n);
                const ss::bedSeries b = p.series();
                const std::vector<double>& tn = p.v[0];
                const ss::monitorState st = ss::monitorTest(b, c, 0.0106, dt, kept);
                const ss::monitorState sf = ss::monitorTest(b, c, 0.0106, dt);
                if (st.steady && sf.steady && st.onset < sf.onset) ++keptUsed;
                kept = st.steady ? st.onset : std::size_t(-1);
                if (st.averaging && st.v.converged) convergedKept = std::min(convergedKept, tn.back());
                if (sf.averaging && sf.v.converged) convergedFree = std::min(convergedFree, tn.back());
            }
            if (convergedKept < convergedFree) ++earlier;
        }
        check(keptUsed == 0, "creep within the tolerance: tests that used the kept onset", keptUsed, 0, 0);
        check(earlier == 0, "  ... seeds converged earlier with the kept onset", earlier, 0, 0);
    }

    // 5f. earliestOnset: the stationary series of 5d (no drift), 0-12 s, with
    //     every window held back to 6 s: before 6 s the bed is never steady
    //     (and says why), no onset lies before 6 s, and the answer comes after
    //     6 s + minAverage; without it the same seeds converge before 6 s
    {
        std::mt19937_64 rng(47);
        const int seeds = 10;
        const double dt = 2e-3;
        ss::monitorSettings c, held;
        c.batches = held.batches = 5;
        held.earliestOnset = 6;
        int steadyBefore = 0, wrongWhy = 0, onsetBefore = 0, convergedHeld = 0,
            convergedTooEarly = 0, freeEarly = 0;
        for (int k = 0; k < seeds; ++k)
        {
            const heightRecord r(ar1(rng, 6000, 0.0, 0.98, 3e-4), dt,
                                 [](double) { return 0.32; });
            const std::vector<double>& t = r.t;
            std::size_t kept = std::size_t(-1), keptFree = std::size_t(-1);
            double firstHeld = 1e9, firstFree = 1e9;
            for (std::size_t n = 50; n <= t.size(); n += 50)
            {
                const seriesPrefix p({&r.t, &r.H, &r.eH, &r.eS, &r.dP, &r.pl}, n);
                const ss::bedSeries b = p.series();
                const std::vector<double>& tn = p.v[0];
                const ss::monitorState st = ss::monitorTest(b, held, 0.1, dt, kept);
                const ss::monitorState sf = ss::monitorTest(b, c, 0.1, dt, keptFree);
                if (tn.back() < 6)
                {
                    if (st.steady) ++steadyBefore;
                    if (st.v.why != "before earliestOnset") ++wrongWhy;
                }
                if (st.steady && tn[st.onset] < 6 - 1e-9) ++onsetBefore;
                if (st.averaging && st.v.converged) firstHeld = std::min(firstHeld, tn.back());
                if (sf.averaging && sf.v.converged) firstFree = std::min(firstFree, tn.back());
                kept = st.steady ? st.onset : std::size_t(-1);
                keptFree = sf.steady ? sf.onset : std::size_t(-1);
            }
            if (firstHeld < 1e9) ++convergedHeld;
            if (firstHeld < 8 - 1e-9) ++convergedTooEarly;
            if (firstFree < 6) ++freeEarly;
        }
        check(steadyBefore == 0, "earliestOnset 6 s: tests steady before 6 s", steadyBefore, 0, 0);
        check(wrongWhy == 0, "  ... tests before 6 s not saying 'before earliestOnset'", wrongWhy, 0, 0);
        check(onsetBefore == 0, "  ... onsets before 6 s", onsetBefore, 0, 0);
        check(convergedTooEarly == 0, "  ... seeds converged before 6 s + minAverage", convergedTooEarly, 0, 0);
        check(convergedHeld == seeds, "  ... seeds converged by 12 s", convergedHeld, seeds, seeds);
        check(freeEarly == seeds, "  ... without it: seeds converged before 6 s", freeEarly, seeds, seeds);
        // a turnover across the floor: the height steady to 5 s, falling 2 mm/s over 5-9 s
        // (8 mm: 3.6 tolerances), steady after; the answer comes from the transient's end
        // (MSER's, within the last ~1.5 mm of the fall), not from 6 s (whose window holds
        // the fall: at 7.5 s 3 mm of it remain), by 16 s.  (Here MSER on the whole series
        // finds the fall's end by itself; the search from the floor on, which monitorTest
        // falls back to, was needed by the alginate bed at 2 L/min, whose turnover ran
        // 12-24 s: without it never steady to 35 s, with it converged at 29.4 s)
        int rampSteadyEarly = 0, rampConverged = 0;
        for (int k = 0; k < seeds; ++k)
        {
            const heightRecord r(ar1(rng, 8000, 0.0, 0.98, 3e-4), dt, [](double t)
                                 { return 0.32 - 2e-3*std::min(std::max(t - 5, 0.0), 4.0); });
            const std::vector<double>& t = r.t;
            std::size_t kept = std::size_t(-1);
            bool converged = false;
            for (std::size_t n = 50; n <= t.size(); n += 50)
            {
                const seriesPrefix p({&r.t, &r.H, &r.eH, &r.eS, &r.dP, &r.pl}, n);
                const ss::monitorState st = ss::monitorTest(p.series(), held, 0.1, dt, kept);
                if (st.averaging && st.v.converged && p.v[0][st.onset] < 7.5) ++rampSteadyEarly;
                kept = st.steady ? st.onset : std::size_t(-1);
                converged = converged || (st.averaging && st.v.converged);
            }
            if (converged) ++rampConverged;
        }
        check(rampSteadyEarly == 0, "  ... a fall over 5-9 s: answers from before 7.5 s",
              rampSteadyEarly, 0, 0);
        check(rampConverged == seeds, "  ... seeds converged by 16 s, from the fall's end",
              rampConverged, seeds, seeds);
    }

    // 6. Batches of 2 tau (5 batches in a window of 10 tau): batch means are
    //    not trusted, the correlation-time estimate is (SE^2 = 2 tau_u var/n);
    //    its 95 % interval must cover mu in ~95 % of the seeds where it is
    //    trusted, at windows of 10 and of 5 true tau (where the low bias of
    //    tau on short series lets it pass), for phi 0.98 and 0.995; at a
    //    window of 100 tau (batches of 20 tau) mostly the batch means (5
    //    batch means fail the lag-1 test by chance in ~1/5 of the seeds)
    for (const double phi : {0.98, 0.995})
    for (const double windows : {10.0, 5.0, 100.0})
    {
        std::mt19937_64 rng(12);
        const double tau = (1 + phi)/(2*(1 - phi));
        const std::size_t n = std::size_t(windows*tau);
        const int seeds = windows > 50 ? 300 : 2000;
        int accepted = 0, covered = 0, byTau = 0;
        for (int k = 0; k < seeds; ++k)
        {
            const double mu = 0.52;
            const auto x = ar1(rng, n, mu, phi, 0.002);
            const ss::estimate e = ss::steadyMean(x, 0, 5);
            if (!e.trusted) continue;
            ++accepted;
            if (std::string(e.method) == "correlationTime") ++byTau;
            if (std::abs(e.mean - mu) <= e.halfWidth95) ++covered;
        }
        const double c = accepted ? double(covered)/accepted : 0;
        char buf[2][120];
        std::snprintf(buf[0], 120, "phi %.3f, window %2.0f tau: coverage where trusted", phi, windows);
        check(c > 0.92 && c < 0.99, buf[0], c, 0.92, 0.99);
        const double a = double(byTau)/seeds;
        if (windows > 50)
        {
            std::snprintf(buf[1], 120, "  ... trusted, by batch means (fraction of seeds)");
            const double bm = double(accepted - byTau)/seeds;
            check(bm > 0.5, buf[1], bm, 0.5, 1);
        }
        else
        {
            std::snprintf(buf[1], 120, "  ... trusted, by the correlation time (fraction of seeds)");
            check(windows < 10 || a > 0.9, buf[1], a, windows < 10 ? 0 : 0.9, 1);
        }
    }

    // 7. A slow drift that no correlation time resolves: 6 s at dt 2e-3 s,
    //    eps 0.5218 -> 0.5210 linearly plus AR(1) noise (sd 3e-4, phi 0.999):
    //    with a tolerance of 0.003 the spread (sd over the window) bounds it
    //    and is trusted; with 1e-4 (below the drift of 8e-4) it is not
    {
        std::mt19937_64 rng(13);
        const int seeds = 100;
        int trustedLoose = 0, trustedTight = 0, spread = 0;
        for (int k = 0; k < seeds; ++k)
        {
            auto x = ar1(rng, 3000, 0.0, 0.999, 3e-4);
            std::vector<double> t(x.size());
            for (std::size_t i = 0; i < x.size(); ++i)
            {
                t[i] = 2e-3*(i + 1);
                x[i] += 0.5218 - 8e-4*t[i]/6;
            }
            // a drift makes tau_int grow with the window: neither batch
            // means nor the correlation time are trusted
            const ss::estimate loose = ss::steadyMean(x, 0, 5, &t, 3e-3);
            const ss::estimate tight = ss::steadyMean(x, 0, 5, &t, 1e-4);
            if (std::string(loose.method) == "spread") ++spread;
            if (loose.trusted && loose.se <= 3e-3) ++trustedLoose;
            if (tight.trusted && std::string(tight.method) == "spread") ++trustedTight;
        }
        check(double(trustedLoose)/seeds > 0.95, "drift 8e-4 < tolerance 3e-3: trusted (fraction)", double(trustedLoose)/seeds, 0.95, 1);
        check(double(trustedTight)/seeds < 0.1, "drift 8e-4 > tolerance 1e-4: trusted by spread (fraction)", double(trustedTight)/seeds, 0, 0.1);
        std::printf("    (estimated by the spread in %d of %d seeds, the rest by the correlation time)\n", spread, seeds);
    }

    // 8. A series with values that are not finite (the load columns of a run
    //    continued from an older bed.dat): no answer, and no floating-point
    //    trap on the way (the solver runs with FOAM_SIGFPE: invalid
    //    operations trap, as here)
    {
        feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
        std::mt19937_64 rng(14);
        auto x = ar1(rng, 4000, 0.0, 0.9, 1e-3);
        std::vector<double> t(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) t[i] = 2e-3*(i + 1);
        for (std::size_t i = 0; i < 1500; ++i) x[i] = std::nan("");
        const ss::estimate e = ss::steadyMean(x, 0, 5, &t, 1e-3);
        const ss::estimate f = ss::steadyMean(x, 1500, 5, &t, 1e-3);
        fedisableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
        check(std::isnan(e.mean) && !e.trusted, "NaN in the window: no answer, not trusted", e.trusted, 0, 0);
        check(std::isfinite(f.mean) && f.trusted, "  ... the finite part from its start: an answer", f.trusted, 1, 1);
    }

    // 9. The convergence verdict on a 6 s window at dt 2e-3 s, 5 batches
    //    (the campaign's): eq. 37, eq. 36, dP, H fluctuating (AR(1), tau
    //    9.5 samples, far inside the tolerances); (a) as is: converged in
    //    >= 90 % of seeds; (b) eq. 37 ramps by 0.006 (2 tolerances) on
    //    noise of sd 1.5e-3: its standard error alone (trusted, 1e-3) is
    //    small, the verdict refuses it and names it (a steeper ramp on less
    //    noise is refused already because no error estimate trusts it); (c) the plume measure grows
    //    linearly from 0 to 0.11 m/s (Beetstra's alumina bed at 60 L/min)
    //    with U = 0.127 m/s and tolerance 0.1 U: refused, named.
    {
        std::mt19937_64 rng(15);
        const int seeds = 200;
        int okA = 0, refusedB = 0, namedB = 0, smallSE_B = 0, refusedC = 0, namedC = 0;
        for (int k = 0; k < seeds; ++k)
        {
            const std::size_t n = 3000;
            std::vector<double> t(n);
            for (std::size_t i = 0; i < n; ++i) t[i] = 2e-3*(i + 1);
            auto eS = ar1(rng, n, 0.6275, 0.9, 3e-4);
            auto eH = ar1(rng, n, 0.6294, 0.9, 2e-4);
            auto dP = ar1(rng, n, 3600, 0.9, 3);
            auto H = ar1(rng, n, 0.38, 0.9, 5e-5);
            auto pl = ar1(rng, n, 0.003, 0.9, 1e-3);
            const double U = 0.127, tolH = 0.003*0.38/(1 - 0.6294);
            auto qs = [&](const std::vector<double>& s, const std::vector<double>& p)
            {
                return std::vector<ss::quantity>
                {
                    {"epsSlope", &s, 3e-3, 3e-3},
                    {"epsHeight", &eH, 3e-3, 3e-3},
                    {"dP", &dP, 18, 18},
                    {"bedHeight", &H, HUGE_VAL, tolH},
                    {"plume", &p, -1, 0.1*U}
                };
            };
            if (ss::convergence(t, qs(eS, pl), 0, 5).converged) ++okA;

            auto ramp = ar1(rng, n, 0.6275, 0.9, 1.5e-3);
            for (std::size_t i = 0; i < n; ++i) ramp[i] += 0.006*t[i]/6;
            const ss::estimate rs = ss::steadyMean(ramp, 0, 5, &t, 3e-3);
            const ss::verdict b = ss::convergence(t, qs(ramp, pl), 0, 5);
            if (!b.converged) ++refusedB;
            if (rs.trusted && rs.se < 3e-3 && b.why.rfind("epsSlope drifts", 0) == 0) ++namedB;
            if (rs.trusted && rs.se < 3e-3) ++smallSE_B;

            auto grow = pl;
            for (std::size_t i = 0; i < n; ++i) grow[i] = std::abs(grow[i] + 0.11*t[i]/6);
            const ss::verdict c = ss::convergence(t, qs(eS, grow), 0, 5);
            if (!c.converged) ++refusedC;
            if (c.why.rfind("plume drifts", 0) == 0) ++namedC;
        }
        check(okA >= 0.9*seeds, "verdict: fluctuations only, converged (seeds)", okA, 0.9*seeds, seeds);
        check(smallSE_B >= 0.9*seeds, "  eq. 37 ramp of 2 tol: trusted SE < tol (seeds)", smallSE_B, 0.9*seeds, seeds);
        check(refusedB == seeds && namedB == smallSE_B, "  ... all refused; those by the drift, naming epsSlope", namedB, smallSE_B, smallSE_B);
        check(refusedC == seeds && namedC == seeds, "  plume growing to 0.11 m/s: refused, named (seeds)", namedC, seeds, seeds);
    }

    std::printf("%s\n", failures ? "steadyStateSeries: FAILED" : "steadyStateSeries: all passed");
    return failures ? 1 : 0;
}
