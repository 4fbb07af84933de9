// Replays a bedStatistics time series (postProcessing/bedStatistics/*/bed.dat)
// through the monitor's decisions (steadyStateStatistics.H: the onset every
// 50 samples, then ss::convergence with the monitor's quantities) and prints
// when it would have called the run converged, or what held it back at the
// end.  A diagnostic: "would this run have stopped with these tolerances?"
//
//   replay bed.dat[,bed.dat...] U_superficial [batches minAverage minBatch
//          tolPorosity tolPressureDrop tolPlume earliestOnset]
//
// A restarted run writes a new series from its start time (0/bed.dat, then
// 2.9/bed.dat, ...), and the restart rewrites the times after the last write
// time that the first run had reached.  Give the files in order, comma
// separated: a sample at or before the last one held replaces the held ones
// from its time on, so the replay sees each time once, as the monitor did.
#include "steadyStateStatistics.H"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace ss = Foam::lsfb::steadyState;

int main(int argc, char** argv)
{
    if (argc < 3)
    {
        std::fprintf(stderr, "usage: %s bed.dat[,bed.dat...] U [B minAverage minBatch tolEps tolDP tolPlume earliestOnset]\n", argv[0]);
        return 2;
    }
    const double U = std::atof(argv[2]);
    const int B = argc > 3 ? std::atoi(argv[3]) : 10;
    const double minAverage = argc > 4 ? std::atof(argv[4]) : 2;
    const double minBatch = argc > 5 ? std::atof(argv[5]) : 1;
    const double tolEps = argc > 6 ? std::atof(argv[6]) : 0.003;
    const double tolDP = argc > 7 ? std::atof(argv[7]) : 0.005;
    const double tolPlume = argc > 8 ? std::atof(argv[8]) : 0.1;
    const double earliestOnset = argc > 9 ? std::atof(argv[9]) : 0;

    std::vector<double> t, H, eH, eS, dP, plume;
    std::size_t replaced = 0;
    std::stringstream files(argv[1]);
    std::string file;
    while (std::getline(files, file, ','))
    {
        std::ifstream in(file);
        if (!in)
        {
            std::fprintf(stderr, "replay: cannot open %s\n", file.c_str());
            return 2;
        }
        std::string line;
        while (std::getline(in, line))
        {
            if (line.empty() || line[0] == '#') continue;
            std::istringstream is(line);
            std::vector<double> v;
            std::string w;
            while (is >> w) v.push_back(w == "nan" ? std::nan("") : std::atof(w.c_str()));
            if (v.size() < 5) continue;
            // a restart's rewrite of times already held: keep the later run's
            std::size_t keep = t.size();
            while (keep > 0 && t[keep - 1] >= v[0] - 1e-9) --keep;
            replaced += t.size() - keep;
            for (auto* x : {&t, &H, &eH, &eS, &dP, &plume}) x->resize(keep);
            t.push_back(v[0]); H.push_back(v[1]); eH.push_back(v[2]);
            eS.push_back(v[3]); dP.push_back(v[4]);
            plume.push_back(v.size() >= 10 ? v[9] : std::nan(""));
        }
    }
    if (replaced)
    {
        std::printf("%zu samples at times written twice replaced by the later run's\n", replaced);
    }
    ss::monitorSettings c;
    c.batches = B;
    c.minAverage = minAverage;
    c.minBatch = minBatch;
    c.tolPorosity = tolEps;
    c.tolPressureDrop = tolDP;
    c.tolPlume = tolPlume;
    c.earliestOnset = earliestOnset;
    const double dt = t.size() > 1 ? t[1] - t[0] : 0;
    std::string why = "no samples";
    std::size_t kept = std::size_t(-1);     // the onset of the previous test, as the monitor keeps it
    for (std::size_t n = 50; n <= t.size(); n += 50)
    {
        // the series as the monitor had them at its n-th sample
        const std::vector<double> tn(t.begin(), t.begin() + n), Hn(H.begin(), H.begin() + n),
            eHn(eH.begin(), eH.begin() + n), eSn(eS.begin(), eS.begin() + n),
            dPn(dP.begin(), dP.begin() + n), pn(plume.begin(), plume.begin() + n);
        const ss::bedSeries s{&tn, &Hn, &eHn, &eSn, &dPn, &pn};
        const ss::monitorState st = ss::monitorTest(s, c, U, dt, kept);
        kept = st.steady ? st.onset : std::size_t(-1);
        if (st.averaging && st.v.converged)
        {
            const std::size_t i0 = st.onset;
            const ss::estimate a = ss::steadyMean(eSn, i0, B, &tn, tolEps);
            const ss::estimate b = ss::steadyMean(eHn, i0, B, &tn, tolEps);
            std::printf("converged at t = %.3f s (onset %.3f s): eq. 37 %.4f +- %.4f, eq. 36 %.4f +- %.4f, plume drift %.3g m/s%s\n",
                tn.back(), tn[i0], a.mean, a.se, b.mean, b.se,
                ss::trend(tn, pn, i0, B).b*(tn.back() - tn[i0]),
                st.v.untested.empty() ? "" : (" (untested: " + st.v.untested + ")").c_str());
            return 0;
        }
        why = st.v.why;
    }
    std::printf("not converged by t = %.3f s: %s\n", t.empty() ? 0.0 : t.back(), why.c_str());
    return 1;
}
