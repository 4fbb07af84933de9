/*---------------------------------------------------------------------------*\
    lsfbDemFoam: unresolved CFD-DEM for liquid-solid fluidized beds
-------------------------------------------------------------------------------
Description
    Statistics of a time series from a pseudo-steady run, with no OpenFOAM
    types (the bedStatistics function object and its test both use it):

    - batchMeans: the mean of samples [from, n) and its standard error by
      non-overlapping batch means (Law and Kelton, Simulation Modeling and
      Analysis, ch. 9.5): the samples are cut into B equal batches (the
      oldest remainder is left out), the batch means are treated as B
      independent samples, SE = sd(batch means)/sqrt(B), and the 95 %
      interval is mean +- t(0.975, B - 1) SE.  Valid while a batch is much
      longer than the series' correlation time; the lag-1 correlation of
      the batch means is returned to show it (near 0 when valid).

    - trend: least-squares slope of x(t) over samples [from, n) and its
      standard error for correlated residuals, SE(b)^2 = s_LR^2 / S_tt,
      with S_tt = sum (t - tmean)^2 and the long-run variance s_LR^2 (the
      variance of the residuals times their integrated correlation time)
      estimated as m var(batch means of the residuals), m the batch size.

    - integratedTime: the integrated autocorrelation time tau_int = 1/2 +
      sum_k rho_k (in samples; var(mean) = 2 tau_int var(x)/n), summed up
      to Sokal's self-consistent window, the first M with M >= c tau(M)
      (c = 5; Sokal, Monte Carlo methods in statistical mechanics, 1997).

    - correlationTimeMean: the mean and SE^2 = 2 tau_u var(x)/n, with tau_u
      tau_int plus twice its statistical error; trusted once n >= 10 tau.

    - steadyMean (what the monitor reports): the batch means where each
      batch holds at least 5 tau_int, else the correlation-time estimate
      where it is trusted (SE never below the batch means' SE).  A bed
      whose porosity from the pressure slope has tau_int ~ 0.8 s (the
      alumina bed) would need 5 batches of 4 s; the correlation time needs
      a window of ~8 s.  Given the sample times and a tolerance, a
      quantity that neither estimate resolves is bounded by its spread,
      SE = sd(x), where it has no trend beyond the tolerance.

    - trendless: the window [t0, t] of length W has no trend when
          |b| W <= max(z SE(b) W, tol),
      i.e. the change of x across the window is not significant (z =
      t(0.975, B - 2): the long-run variance has ~B - 2 degrees of freedom;
      on AR(1) series the test passes ~92 % of trendless windows) or is
      below the given tolerance.

    - mserTruncation: the end of the initial transient by the marginal
      standard error rule (White, Simulation 69 (1997) 323-334; MSER-m on
      batch means of m samples): the truncation d that minimises
          sum_{k >= d} (y_k - ybar_d)^2 / (K - d)^2
      over the K batch means y_k, i.e. the standard error of the mean of
      what is kept, sought over d <= K/2.  A minimum at K/2 means the
      transient may not be over (the rule's own restriction): the first
      half is then transient, and the rule is applied once more, to the
      second half (at least 10 batches).  For a ramp that ends at T_r it
      finds T_r; the first pass alone needs a series of 2 T_r, the second
      finds it once the series is ~4/3 T_r long (a bed that settles for
      20 s: at ~27 s instead of 40 s).  A further pass, on the last
      quarter, was tried and rejected: on synthetic settling it accepted
      onsets in the middle of the ramp (a short window whose drift the
      noise hid below the tolerance).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef lsfb_steadyStateStatistics_H
#define lsfb_steadyStateStatistics_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace Foam
{
namespace lsfb
{
namespace steadyState
{

//- Student's t quantile t(0.975, dof), dof >= 1
inline double t975(const int dof)
{
    static const double tab[] =
    {
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262,
        2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101,
        2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052,
        2.048, 2.045, 2.042
    };
    if (dof < 1) return HUGE_VAL;
    if (dof <= 30) return tab[dof - 1];
    return 1.960 + 2.4/dof;     // within 0.002 above 30 dof
}


struct estimate
{
    double mean = 0;
    double se = HUGE_VAL;           // standard error of the mean
    double halfWidth95 = HUGE_VAL;  // t(0.975, B-1) se
    double lag1 = 0;                // lag-1 correlation of the batch means
    std::size_t samples = 0;        // samples used (B m)
    std::size_t batchSize = 0;      // m
    int batches = 0;                // B
    double tau = HUGE_VAL;          // tau_int [samples] (correlationTime)
    double tauUpper = HUGE_VAL;     // tau_u: tau_int plus twice its error
    bool trusted = false;           // steadyMean: valid by its own rule
    const char* method = "batchMeans";
};


//- Mean and standard error of x[from, n) by B batch means
inline estimate batchMeans
(
    const std::vector<double>& x,
    const std::size_t from,
    const int B
)
{
    estimate e;
    const std::size_t n = x.size() > from ? x.size() - from : 0;
    if (B < 2 || n < std::size_t(2*B))
    {
        return e;
    }
    const std::size_t m = n/B;
    const std::size_t start = x.size() - m*B;   // drop the oldest remainder

    std::vector<double> bm(B, 0.0);
    for (int b = 0; b < B; ++b)
    {
        double s = 0;
        for (std::size_t i = 0; i < m; ++i)
        {
            s += x[start + b*m + i];
        }
        bm[b] = s/m;
    }
    double mean = 0;
    for (const double v : bm) mean += v;
    mean /= B;
    double var = 0, c1 = 0;
    for (int b = 0; b < B; ++b)
    {
        var += (bm[b] - mean)*(bm[b] - mean);
        if (b > 0) c1 += (bm[b] - mean)*(bm[b - 1] - mean);
    }
    e.mean = mean;
    e.se = std::sqrt(var/(B - 1)/B);
    e.halfWidth95 = t975(B - 1)*e.se;
    e.lag1 = var > 0 ? c1/var : 0;
    e.samples = m*B;
    e.batchSize = m;
    e.batches = B;
    return e;
}


struct slope
{
    double b = 0;               // dx/dt
    double se = HUGE_VAL;       // its standard error (correlated residuals)
    std::size_t samples = 0;
};


//- Least-squares slope of x(t) over [from, n), SE with B residual batches
inline slope trend
(
    const std::vector<double>& t,
    const std::vector<double>& x,
    const std::size_t from,
    const int B
)
{
    slope s;
    const std::size_t n = x.size() > from ? x.size() - from : 0;
    if (n < std::size_t(std::max(2*B, 3)))
    {
        return s;
    }
    double tm = 0, xm = 0;
    for (std::size_t i = from; i < x.size(); ++i)
    {
        tm += t[i];
        xm += x[i];
    }
    tm /= n;
    xm /= n;
    double Stt = 0, Stx = 0;
    for (std::size_t i = from; i < x.size(); ++i)
    {
        Stt += (t[i] - tm)*(t[i] - tm);
        Stx += (t[i] - tm)*(x[i] - xm);
    }
    if (Stt <= 0)
    {
        return s;
    }
    s.b = Stx/Stt;
    s.samples = n;

    std::vector<double> res(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        res[i] = x[from + i] - (xm + s.b*(t[from + i] - tm));
    }
    const estimate r = batchMeans(res, 0, B);
    // long-run variance of the residuals: m var(batch means)
    const double sLR2 = double(r.batchSize)*r.se*r.se*r.batches;
    s.se = std::sqrt(sLR2/Stt);
    return s;
}


struct correlation
{
    double tau = HUGE_VAL;      // integrated autocorrelation time [samples]
    bool found = false;         // window M >= c tau(M) reached within maxLag
    std::size_t window = 0;     // Sokal's window M (lags summed)
    double mean = 0;            // mean of the series
    double sumSquares = 0;      // sum of squared deviations from it (n var)
};


//- Integrated autocorrelation time of x[from, n), lags up to maxLag
inline correlation integratedTime
(
    const std::vector<double>& x,
    const std::size_t from,
    const std::size_t maxLag,
    const double c = 5
)
{
    correlation r;
    const std::size_t n = x.size() > from ? x.size() - from : 0;
    if (n < 4)
    {
        return r;
    }
    double mean = 0;
    for (std::size_t i = from; i < x.size(); ++i) mean += x[i];
    mean /= n;
    double c0 = 0;
    for (std::size_t i = from; i < x.size(); ++i)
    {
        c0 += (x[i] - mean)*(x[i] - mean);
    }
    r.mean = mean;
    r.sumSquares = c0;
    if (c0 <= 0)
    {
        r.tau = 0.5;
        r.found = true;
        r.window = 0;
        return r;
    }
    double tau = 0.5;
    const std::size_t L = std::min(maxLag, n - 1);
    for (std::size_t k = 1; k <= L; ++k)
    {
        double ck = 0;
        for (std::size_t i = from; i + k < x.size(); ++i)
        {
            ck += (x[i] - mean)*(x[i + k] - mean);
        }
        tau += ck/c0;
        if (double(k) >= c*tau)
        {
            r.tau = std::max(tau, 0.5);
            r.found = true;
            r.window = k;
            return r;
        }
    }
    r.tau = std::max(tau, 0.5);
    r.window = L;
    return r;
}


//- Mean of x[from, n) and its standard error from the integrated
//  autocorrelation time over the whole window (lags up to n/2):
//      SE^2 = 2 tau_u var(x)/n,  tau_u = tau (1 + 2 sqrt(2 (2 M + 1)/n)),
//  tau_u being tau plus twice its statistical error (Madras and Sokal,
//  J. Stat. Phys. 50 (1988) 109: var(tau)/tau^2 ~ 2 (2 M + 1)/n, M the
//  window); halfWidth95 = t(0.975, n/(2 tau_u) - 1) SE.  Trusted once the
//  window is found and n >= 10 tau: on AR(1) series the interval then covers
//  the mean in >= 93 % of seeds, even where the low bias of tau on a short
//  series lets a window of 5 true tau pass (test/bedStatistics).
inline estimate correlationTimeMean
(
    const std::vector<double>& x,
    const std::size_t from
)
{
    estimate e;
    e.method = "correlationTime";
    const std::size_t n = x.size() > from ? x.size() - from : 0;
    if (n < 20)
    {
        return e;
    }
    const correlation c = integratedTime(x, from, n/2);
    const double var = c.sumSquares/(n - 1);
    const double tauU =
        c.tau*(1 + 2*std::sqrt(2*(2*double(c.window) + 1)/double(n)));
    e.mean = c.mean;
    e.se = std::sqrt(2*tauU*var/n);
    const double dof = n/(2*tauU) - 1;
    e.halfWidth95 =
        std::isfinite(dof) ? t975(int(std::max(1.0, std::min(dof, 1e6))))*e.se : HUGE_VAL;
    e.samples = n;
    e.batchSize = 1;
    e.batches = int(std::min<std::size_t>(n, 1000000));
    e.tau = c.tau;
    e.tauUpper = tauU;
    e.trusted = c.found && double(n) >= 10*c.tau;
    return e;
}


//- Is x trendless over samples [from, n) (a window of length W)?
inline bool trendless
(
    const std::vector<double>& t,
    const std::vector<double>& x,
    const std::size_t from,
    const int B,
    const double z,
    const double tol
)
{
    const slope s = trend(t, x, from, B);
    if (s.samples == 0)
    {
        return false;
    }
    const double W = t.back() - t[from];
    return std::abs(s.b)*W <= std::max(z*s.se*W, tol);
}


//- MSER-m truncation on x[from, n): the index of the steady part's first
//  sample, or n when the minimum lies at or beyond half of the batches
//  (or there are fewer than 10 batches)
inline std::size_t mserFrom
(
    const std::vector<double>& x,
    const std::size_t from,
    const std::size_t m
)
{
    const std::size_t n = x.size();
    const std::size_t K = (m > 0 && n > from) ? (n - from)/m : 0;
    if (K < 10)
    {
        return n;
    }
    std::vector<double> y(K, 0.0);
    for (std::size_t k = 0; k < K; ++k)
    {
        for (std::size_t i = 0; i < m; ++i) y[k] += x[from + k*m + i];
        y[k] /= m;
    }
    // suffix sums of y and y^2
    std::vector<double> s1(K + 1, 0.0), s2(K + 1, 0.0);
    for (std::size_t k = K; k-- > 0;)
    {
        s1[k] = s1[k + 1] + y[k];
        s2[k] = s2[k + 1] + y[k]*y[k];
    }
    // The minimum is sought over the first half only: in a bed that is steady
    // far within the tolerances, a run of close batch means near the end can
    // make the statistic smallest there, and the onset would jump to the end
    // of the series at random.  A minimum at the half's boundary means the
    // transient may not be over (the rule's own restriction).
    std::size_t best = 0;
    double bestVal = HUGE_VAL;
    for (std::size_t d = 0; d <= K/2 && d + 5 <= K; ++d)
    {
        const double nk = double(K - d);
        const double ss = s2[d] - s1[d]*s1[d]/nk;      // sum of squares
        const double v = std::max(ss, 0.0)/(nk*nk);
        if (v < bestVal)
        {
            bestVal = v;
            best = d;
        }
    }
    return best < K/2 ? from + best*m : n;
}


//- MSER-m truncation: the first sample index of the steady part of x, or
//  x.size() when none is found.  The rule on the whole series first; where
//  its minimum lies at the half's boundary the first half is transient, and
//  the rule is applied to the second half (halvings = 1): a long transient
//  is found ending once the steady part is half as long as it, not only
//  once it is as long.  Each pass keeps the rule's own guard (the minimum
//  within its first half).
inline std::size_t mserTruncation
(
    const std::vector<double>& x,
    const std::size_t m,
    const int halvings = 1
)
{
    std::size_t from = 0;
    for (int h = 0; h <= halvings; ++h)
    {
        const std::size_t i0 = mserFrom(x, from, m);
        if (i0 < x.size())
        {
            return i0;
        }
        const std::size_t K = m > 0 ? (x.size() - from)/m : 0;
        if (K < 20)
        {
            break;
        }
        from += (K/2)*m;
    }
    return x.size();
}


//- The onset the bedStatistics monitor tries on x (the bed height, checked
//  every m samples): MSER's truncation, or, where its minimum lies at the
//  boundary of its search (the transient may not be over by its rule), the
//  middle of a series of at least 20 batches; the caller then accepts it
//  only if the window from it has no trend beyond the tolerance
//  (trendless).  A nearly frozen bed creeps by far less than the tolerance
//  with still less noise, which keeps MSER's minimum at the boundary
//  however long it runs.
inline std::size_t onsetCandidate(const std::vector<double>& x, const std::size_t m)
{
    const std::size_t i0 = mserTruncation(x, m);
    if (i0 >= x.size() && m > 0 && x.size() >= 20*m)
    {
        return (x.size()/2/m)*m;
    }
    return i0;
}


//- The answer the bedStatistics monitor reports for x[from, n):
//  - batch means of B batches where they are trusted: each batch at least
//    5 tau_u long (tau_int summed over lags up to half the window, plus
//    twice its error: tau_int from a short series is biased low, and
//    batches of 2 true tau passed as 5) and |lag-1 correlation of the batch
//    means| < 0.5;
//  - else the correlation-time estimate where it is trusted (n >= 10 tau),
//    with SE the larger of its own and that of the batch means (a bed that
//    oscillates has a small tau_int, its correlations nearly cancelling,
//    while batch means longer than the period still see it);
//  - else, where the sample times t and a tolerance are given, the spread:
//    SE = sd(x) over the window (the error of the mean were the whole
//    window one correlated sample), trusted where the window has no trend
//    beyond the tolerance (trendless).  Not a 95 % interval: a bound for a
//    quantity whose correlation time the window cannot resolve, e.g. a
//    slow drift far below the tolerance (the alumina bed's eq. 37 porosity
//    drifts by 1e-4/s with fluctuations of 5e-4);
//  - else the batch means, marked not trusted.
inline estimate steadyMean
(
    const std::vector<double>& x,
    const std::size_t from,
    const int B,
    const std::vector<double>* t = nullptr,
    const double tol = 0
)
{
    // a series with a value that is not finite (a column that an older
    // bed.dat lacks, a ratio with nothing to divide by) has no answer; its
    // statistics are not computed (a NaN converted to an integer would trap
    // under FOAM_SIGFPE)
    for (std::size_t i = from; i < x.size(); ++i)
    {
        if (!std::isfinite(x[i]))
        {
            estimate e;
            e.mean = std::nan("");
            e.samples = x.size() - from;
            e.method = "notFinite";
            return e;
        }
    }
    estimate b = batchMeans(x, from, B);
    estimate c = correlationTimeMean(x, from);
    b.tau = c.tau;
    b.tauUpper = c.tauUpper;
    if
    (
        b.batches == B && c.trusted
     && 5*c.tauUpper <= double(b.batchSize) && std::abs(b.lag1) < 0.5
    )
    {
        b.trusted = true;
        return b;
    }
    if (c.trusted && b.batches == B)
    {
        if (b.se > c.se)
        {
            c.halfWidth95 *= b.se/c.se;
            c.se = b.se;
        }
        return c;
    }
    if (t && b.batches == B)
    {
        estimate s = c;
        s.method = "spread";
        const std::size_t n = x.size() - from;
        double var = 0;
        for (std::size_t i = from; i < x.size(); ++i)
        {
            var += (x[i] - c.mean)*(x[i] - c.mean);
        }
        s.se = std::max(std::sqrt(var/(n - 1)), b.se);
        s.halfWidth95 = 1.96*s.se;
        s.trusted = trendless(*t, x, from, B, t975(B - 2), tol);
        return s;
    }
    b.trusted = false;
    return b;
}


//- One quantity of a monitor's answer and what its convergence asks of it
struct quantity
{
    const char* name;
    const std::vector<double>* x;
    //- the largest standard error accepted (by a trusted estimate,
    //  steadyMean); HUGE_VAL: any, as long as it is trusted; < 0: untested
    double tolSE;
    //- the largest straight-line change across the window accepted
    //  (|b W|); < 0: untested.  Also the spread tolerance of steadyMean.
    double tolDrift;
};


struct verdict
{
    bool converged = false;
    //- the first quantity that holds the answer back, and how
    std::string why;
    //- drift tests skipped: the quantities whose window holds values that
    //  are not finite (a column an older bed.dat lacks)
    std::string untested;
};


//- Has the answer over samples [from, n) converged?  Every standard error
//  below its tolerance, each from a trusted estimate (steadyMean), and no
//  quantity drifting beyond its tolerance across the window (the change
//  of its least-squares line across the window, |b W| <= tolDrift, however
//  noisy: a quantity whose line moves by more than the tolerance is not
//  settled at that tolerance, significant or not; the window grows until
//  the noise in b W falls below it).  The
//  second test is not implied by the first: a batch-means error is small
//  on a series that creeps steadily (the batch means of a ramp are
//  regular), so a porosity that drifts by 3 tolerances across the window
//  passed the first alone, and the mean of a quantity that drifts is only
//  as good as its drift.  Quantities are tested in the given order.
inline verdict convergence
(
    const std::vector<double>& t,
    const std::vector<quantity>& qs,
    const std::size_t from,
    const int B
)
{
    verdict v;
    char buf[256];
    if (from >= t.size())
    {
        v.why = "no window";
        return v;
    }
    const double W = t.back() - t[from];
    for (const quantity& q : qs)
    {
        const std::vector<double>& x = *q.x;
        bool finite = true;
        for (std::size_t i = from; i < x.size(); ++i)
        {
            finite = finite && std::isfinite(x[i]);
        }
        if (q.tolSE >= 0)
        {
            const estimate e = steadyMean(x, from, B, &t, std::max(q.tolDrift, 0.0));
            if (!e.trusted)
            {
                std::snprintf
                (
                    buf, sizeof(buf), "%s: no trusted standard error yet (%s)",
                    q.name, e.method
                );
                v.why = buf;
                return v;
            }
            if (e.se > q.tolSE)
            {
                std::snprintf
                (
                    buf, sizeof(buf), "%s: standard error %.3g > %.3g",
                    q.name, e.se, q.tolSE
                );
                v.why = buf;
                return v;
            }
        }
        if (q.tolDrift >= 0)
        {
            if (!finite)
            {
                v.untested += v.untested.empty() ? q.name : std::string(" ") + q.name;
                continue;
            }
            // the straight line's change itself within the tolerance, not
            // only "not significantly beyond it": with 5 batches a plume
            // growing by 7 tolerances passed as noise (Beetstra's alumina
            // bed at 75 L/min)
            const double drift = trend(t, x, from, B).b*W;
            if (!(std::abs(drift) <= q.tolDrift))
            {
                std::snprintf
                (
                    buf, sizeof(buf),
                    "%s drifts by %.3g across the window (tolerance %.3g)",
                    q.name, drift, q.tolDrift
                );
                v.why = buf;
                return v;
            }
        }
    }
    v.converged = true;
    return v;
}


//- First sample index at or after time t0 (t sorted)
inline std::size_t indexAt(const std::vector<double>& t, const double t0)
{
    return std::size_t
    (
        std::lower_bound(t.begin(), t.end(), t0) - t.begin()
    );
}


//- The bedStatistics monitor's settings (its dictionary's entries)
struct monitorSettings
{
    int batches = 10;
    double minAverage = 2;          // [s]
    double minBatch = 1;            // [s]
    double tolPorosity = 0.003;
    double tolPressureDrop = 0.005; // relative
    double tolPlume = 0.1;          // of the superficial velocity
    double earliestOnset = 0;       // [s] no window starts before it
};


//- The series of bed.dat the monitor decides on (same length each)
struct bedSeries
{
    const std::vector<double>* t;
    const std::vector<double>* H;           // bed height [m]
    const std::vector<double>* epsHeight;   // eq. 36
    const std::vector<double>* epsSlope;    // eq. 37
    const std::vector<double>* dP;          // [Pa]
    const std::vector<double>* plume;       // m = 1 mode of vz [m/s]
};


//- The quantities of the monitor's answer from sample i0 with their
//  tolerances: porosity; pressure drop relative to its mean; for the bed
//  height the change that moves eq. 36 by the porosity tolerance; the
//  plume's change against tolPlume times the superficial velocity U (a
//  still bed's measure is noise of ~0.01 U)
inline std::vector<quantity> monitorQuantities
(
    const bedSeries& s,
    const std::size_t i0,
    const monitorSettings& c,
    const double U
)
{
    const double tolDP =
        c.tolPressureDrop*std::abs(batchMeans(*s.dP, i0, c.batches).mean);
    const double eH = s.epsHeight->empty() ? 1 : s.epsHeight->back();
    const double tolH =
        (eH < 1 && !s.H->empty() && s.H->back() > 0)
      ? c.tolPorosity*s.H->back()/(1 - eH)
      : HUGE_VAL;
    return
    {
        {"epsSlope", s.epsSlope, c.tolPorosity, c.tolPorosity},
        {"epsHeight", s.epsHeight, c.tolPorosity, c.tolPorosity},
        {"dP", s.dP, tolDP, tolDP},
        {"bedHeight", s.H, HUGE_VAL, tolH},
        {"plume", s.plume, -1, U > 0 ? c.tolPlume*U : HUGE_VAL}
    };
}


//- The monitor's state after the series' newest sample (tested every 50)
struct monitorState
{
    //- the onset's sample; the series' size where the bed is not steady
    std::size_t onset = 0;
    bool steady = false;
    //- the window is at least minAverage long (convergence was tested)
    bool averaging = false;
    //- converged, or what holds the answer back
    verdict v;
};


//- The bedStatistics monitor's decision on the series as they stand
//  (the function object and the replay of a bed.dat share it):
//  - onset: the end of the bed height's transient (onsetCandidate: MSER
//    on batches of 50 samples, or the middle where MSER's minimum lies at
//    its boundary), accepted where the window from it on has no trend in
//    the bed height beyond the change that moves eq. 36 by the porosity
//    tolerance (trendless); the onset of the previous test (`kept`), where
//    earlier than the candidate, kept while its window has no significant
//    trend (the t test without the tolerance).  On a series stationary from
//    its start (a run seeded from a converged one) MSER's minimum wanders
//    among equally good truncations (the paper-settings check of alumina at
//    45 L/min: 8.0 s, then 10.95 s, then 7.95 s), and every move later
//    restarted the window that the batches and minAverage count;
//  - after minAverage seconds of window: convergence (every standard error
//    trusted and below its tolerance, no answer drifting and no plume
//    growing beyond their tolerances) with batches of at least minBatch
//    seconds (dt: the sample interval): a bed that oscillates (the half
//    alumina bed: ~0.55 s) has a small tau_int, its autocorrelation nearly
//    summing to zero, while batches shorter than a few periods alternate.
inline monitorState monitorTest
(
    const bedSeries& s,
    const monitorSettings& c,
    const double U,
    const double dt,
    const std::size_t kept = std::size_t(-1)
)
{
    monitorState st;
    const std::vector<double>& t = *s.t;
    const std::size_t n = t.size();
    const int B = c.batches;
    st.onset = n;
    if (n == 0)
    {
        st.v.why = "no samples";
        return st;
    }
    // the earliest onset the case allows (the paper, sec. 4: its comparisons
    // start 5 s after the pseudo-steady state, 15 s for alginate): before it
    // the bed is not steady; after it the candidate is MSER's, held back to
    // that time, and where the bed height moves in the window from there
    // (a turnover that runs across it), the end of the transient that MSER
    // finds in the series from that time on
    const std::size_t first = indexAt(t, c.earliestOnset);
    if (first >= n)
    {
        st.v.why = "before earliestOnset";
        return st;
    }
    const double eH = s.epsHeight->back(), H = s.H->back();
    const double tolH =
        (eH < 1 && H > 0) ? c.tolPorosity*H/(1 - eH) : HUGE_VAL;
    const auto heightSteadyFrom = [&](const std::size_t i)
    {
        return i < n && trendless(t, *s.H, i, B, t975(B - 2), tolH);
    };
    std::size_t candidate = std::max(onsetCandidate(*s.H, 50), first);
    bool steadyFrom = heightSteadyFrom(candidate);
    if (first > 0 && !steadyFrom)
    {
        candidate = first + onsetCandidate
        (
            std::vector<double>(s.H->begin() + first, s.H->end()), 50
        );
        steadyFrom = heightSteadyFrom(candidate);
    }
    // the candidate must pass its own test: the kept onset never makes the
    // bed steady where the candidate alone would not
    if (!steadyFrom)
    {
        st.v.why = "the bed height is not steady (transient or drift)";
        return st;
    }
    // the verdict on the window from onset i (trendless)
    const auto from = [&](const std::size_t i)
    {
        monitorState w;
        w.onset = i;
        w.steady = true;
        if (t.back() - t[i] < c.minAverage*(1 - 1e-9))
        {
            w.v.why = "the window is shorter than minAverage";
            return w;
        }
        w.averaging = true;
        w.v = convergence(t, monitorQuantities(s, i, c, U), i, B);
        const double batchSeconds = double((n - i)/std::size_t(B))*dt;
        if (batchSeconds < c.minBatch*(1 - 1e-9))
        {
            char buf[80];
            std::snprintf
            (
                buf, sizeof(buf), "batches of %.3g s < minBatch %.3g s",
                batchSeconds, c.minBatch
            );
            w.v.converged = false;
            w.v.why = buf;
        }
        return w;
    };
    // the kept onset, where earlier, while its window has no significant
    // trend at all (the t test alone, no tolerance: a bed that creeps within
    // the tolerance, alginate with Di Felice's drag at 5 L/min rising 0.3
    // mm/s, would stop 0.0024 below where it goes); where its answer has not
    // converged but the candidate's has (a kept window whose standard errors
    // are not trusted), the candidate's answer
    if (kept < candidate && trendless(t, *s.H, kept, B, t975(B - 2), 0))
    {
        const monitorState early = from(kept);
        if (early.averaging && early.v.converged)
        {
            return early;
        }
        const monitorState late = from(candidate);
        return (late.averaging && late.v.converged) ? late : early;
    }
    return from(candidate);
}


} // End namespace steadyState
} // End namespace lsfb
} // End namespace Foam

#endif
