/**
 * @file ContactForce.cpp
 * @brief Particle-particle contact force: Hertz-Mindlin with tangential history, Coulomb limit
 *        and constant-torque rolling friction (paper sec. 2.1, eqs. 4-7, Table 1).
 *
 * For a pair (i, j), n = (x_j - x_i)/|x_j - x_i|, overlap dn = R_i + R_j - |x_j - x_i|:
 *   v_ij  = v_i - v_j + (R_i w_i + R_j w_j) x n           relative velocity at the contact
 *   vn    = v_ij . n,   v_t = v_ij - vn n
 *   F_n,i = -(k_n dn + gamma_n vn) n                          (eq. 4, normal part)
 *   dt_t  = projected onto the tangent plane, then += v_t dt  (stored per pair)
 *   F_t,i = -k_t dt_t - gamma_t v_t, limited to mu_s |F_n|    (eq. 4, 5; when limited, dt_t is
 *           reset to -(F_t + gamma_t v_t)/k_t so the spring stays on the Coulomb cone)
 *   M_t,i = R_i n x F_t,i,  M_t,j = R_j n x F_t,i             (eq. 6)
 *   M_r,i = -mu_r k_n dn R* w_r/|w_r| = -M_r,j                (eq. 7)
 * k_n, k_t, gamma_n, gamma_t from Table 1 (see makePairConstants in System.cpp). The law is
 * written once as scalar code, law::hertzMindlin in ContactLaw.hpp (used by the walls); the
 * vectorised block kernel below is checked against it contact by contact (test_contact,
 * ContactLaw.BlockKernelEqualsScalarLaw): change both together.
 *
 * Eq. (7) as printed uses |f_ct|; LIGGGHTS' rolling_friction cdt and Lethe use the normal
 * force, and so do we: the elastic normal force k_n dn (as cdt), and w_r = w_i - w_j projected
 * onto the tangent plane (rolling, not twisting, is resisted; cdt's default).
 *
 * Threads: the rows are split into ranges [rowBegin[r], rowBegin[r+1]) (particles sorted along
 * the cells, so a contiguous slab of space), one per thread, balanced on the work per row. A pair whose partner j is in the same range is
 * accumulated directly; otherwise its reaction is deferred and applied after a barrier, by the
 * owner of j, in range order. The sum order is therefore fixed for a given thread count:
 * results are deterministic. Pairs, walls, deferred reactions and the closing half kick share
 * one parallel region per step (few barriers: robust on a loaded machine).
 */
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>

#include "ContactLaw.hpp"
#include "SystemImpl.hpp"

namespace dem {

namespace {

/// Contacts are processed in blocks of consecutive inner-list candidates: a branch-free pass
/// packs the candidates that may touch (centre distance below R_i + R_j, with a margin: the law
/// decides), a branch-free loop evaluates the law on the packed candidates with a touch mask
/// (vectorised: SSE2 by default, AVX2/AVX-512 clones picked at run time), and a scalar pass
/// scatters forces, torques and histories; the other candidates lose their history. In a packed
/// bed ~80% of the candidates touch; in a fluidized one ~10% (alginate at 4.5 L/min: 1.6
/// candidates per particle, 0.18 touching), whose law would otherwise run on nine lanes in ten
/// for exact zeros. A dense bed skips the packing (kPackBelow) and runs the law on every
/// candidate. A packed contact may take another lane of the vector loop, so its force can differ
/// in the last bits (test_law: vector body and remainder agree to ~1e-12), as on another thread
/// count. 64 contacts a block keep the buffers in L1.
constexpr int kBlock = 64;
/// The packing pass's margin on (R_i + R_j)^2: generous against the last bit of a contracted
/// (FMA) distance in the law's clones, so the law, not the packing, decides every touch.
constexpr double kPackReach = 1.0 + 1e-9;
/// Pack while the touching pairs are fewer than this share of the Verlet list's entries: in a
/// packed bed ~54 % of them touch (5.5 entries and ~3 contacts a particle), and the law on
/// every candidate is 6-8 % faster than the packing pass plus the law on ~80 %; in fluidized
/// beds 5-15 % touch, and packing is 1.5-1.7x faster (src/dem/README.md).
constexpr double kPackBelow = 0.4;
/// Added to the law's denominators (see lawBody): far below any touching value (it changes none
/// of their bits), far above the overflow of 1/x.
constexpr double kTiny = 1e-150;

/// Per-contact pair constants, only for several radii or materials (filled by a scalar pass),
/// and the packed candidates of a block: their place in the block, rows, partners, histories.
struct BlockIn {
  alignas(64) double rs[kBlock], rStar[kBlock], mStar[kBlock], ri[kBlock], rj[kBlock];
  double kn[kBlock], kt[kBlock], gn[kBlock], gt[kBlock], mus[kBlock], mur[kBlock];
  double h[3 * kBlock];
  int at[kBlock], i[kBlock], j[kBlock];
  int identity[kBlock];  ///< 0, 1, ...: the places of an unpacked block
  BlockIn() {
    for (int c = 0; c < kBlock; ++c) identity[c] = c;
  }
};
/// Where the law reads the kinematics of a block of candidates: the packed x, v, w arrays, the
/// row i and partner j of each candidate, and its stored tangential overlap h (3 per candidate).
struct BlockSource {
  const double* X;
  const double* V;
  const double* W;
  const int* ci;
  const int* cj;
  const double* h;
};
/// Outputs: force on i, torques on i and j, new overlap h, overlap ratio dn/(R_i + R_j), touch
/// (1 or 0). Everything is exactly 0 for a candidate that does not touch.
struct BlockOut {
  alignas(64) double fx[kBlock], fy[kBlock], fz[kBlock];
  double tix[kBlock], tiy[kBlock], tiz[kBlock];
  double tjx[kBlock], tjy[kBlock], tjz[kBlock];
  double hx[kBlock], hy[kBlock], hz[kBlock];
  double ov[kBlock], touch[kBlock];
};
/// The pair constants when every particle has one radius and one material.
struct UniformPair {
  double rs, rStar, mStar, ri, rj, kn, kt, gn, gt, mus, mur;
};

/// The law on one block, gathering the kinematics itself (vector gathers in the AVX2/AVX-512
/// clones): separation d = x_j - x_i, relative velocity v_i - v_j, lever sum a = R_i w_i + R_j w_j,
/// relative spin w_i - w_j.
template <bool kUniform, bool kRolling>
inline __attribute__((always_inline)) void lawBody(
    int n, double dt, const double* __restrict X, const double* __restrict V,
    const double* __restrict W, const int* __restrict ci, const int* __restrict cj,
    const double* __restrict H, const BlockIn* __restrict in, const UniformPair& uniform,
    BlockOut* __restrict out) {
  // local copies: loads that the vectoriser may speculate
  const UniformPair u = uniform;
  // the outputs never alias the inputs (restrict is lost on the clones' gathers)
#pragma GCC ivdep
  for (int c = 0; c < n; ++c) {
    const int i3 = 3 * ci[c], j3 = 3 * cj[c];
    const double rs = kUniform ? u.rs : in->rs[c];
    const double rStar = kUniform ? u.rStar : in->rStar[c];
    const double mStar = kUniform ? u.mStar : in->mStar[c];
    const double ri = kUniform ? u.ri : in->ri[c], rj = kUniform ? u.rj : in->rj[c];
    const double dx = X[j3] - X[i3], dy = X[j3 + 1] - X[i3 + 1], dz = X[j3 + 2] - X[i3 + 2];
    const double dist2 = dx * dx + dy * dy + dz * dz;
    const bool touch = (dist2 < rs * rs) & (dist2 > 0.0);
    const double dist = std::sqrt(dist2);
    // Every lane is computed (vector code): kTiny is added to each denominator, so a lane that
    // does not touch raises no FP exception either (OpenFOAM traps them: FOAM_SIGFPE). Added, not
    // a floor: with -fno-trapping-math GCC turns 1/max(x, kTiny) into a division by x and a
    // select (the AVX2 clone divided by the zero stiffness of a lane that does not touch and
    // died of SIGFPE); it cannot split a sum. kTiny changes no touching value.
    const double inv = 1.0 / (dist + kTiny);
    const double n0 = dx * inv, n1 = dy * inv, n2 = dz * inv;
    const double dn = touch ? std::max(rs - dist, 0.0) : 0.0;
    const double wi0 = W[i3], wi1 = W[i3 + 1], wi2 = W[i3 + 2];
    const double wj0 = W[j3], wj1 = W[j3 + 1], wj2 = W[j3 + 2];
    const double a0 = ri * wi0 + rj * wj0, a1 = ri * wi1 + rj * wj1, a2 = ri * wi2 + rj * wj2;
    const double u0 = (V[i3] - V[j3]) + (a1 * n2 - a2 * n1);
    const double u1 = (V[i3 + 1] - V[j3 + 1]) + (a2 * n0 - a0 * n2);
    const double u2 = (V[i3 + 2] - V[j3 + 2]) + (a0 * n1 - a1 * n0);
    const double hx = H[3 * c], hy = H[3 * c + 1], hz = H[3 * c + 2];
    const double vn = u0 * n0 + u1 * n1 + u2 * n2;
    const double vt0 = u0 - vn * n0, vt1 = u1 - vn * n1, vt2 = u2 - vn * n2;
    // Table 1 stiffness and damping
    const double sq = std::sqrt(rStar * dn);
    const double q = std::sqrt(mStar * sq);
    const double kn = (kUniform ? u.kn : in->kn[c]) * sq, kt = (kUniform ? u.kt : in->kt[c]) * sq;
    const double gn = (kUniform ? u.gn : in->gn[c]) * q, gt = (kUniform ? u.gt : in->gt[c]) * q;
    const double fnMag = kn * dn + gn * vn;  // > 0: repulsive (eq. 4)
    // tangential overlap: projected onto the current tangent plane, then integrated
    const double hn = hx * n0 + hy * n1 + hz * n2;
    const double h0 = hx - hn * n0 + vt0 * dt;
    const double h1 = hy - hn * n1 + vt1 * dt;
    const double h2 = hz - hn * n2 + vt2 * dt;
    double ft0 = -kt * h0 - gt * vt0, ft1 = -kt * h1 - gt * vt1, ft2 = -kt * h2 - gt * vt2;
    const double ftm2 = ft0 * ft0 + ft1 * ft1 + ft2 * ft2;
    const double lim = (kUniform ? u.mus : in->mus[c]) * std::fabs(fnMag);
    const bool slide = ftm2 > lim * lim;  // Coulomb limit, eq. (5)
    const double sc = slide ? lim / std::sqrt(ftm2 + kTiny) : 1.0;
    ft0 *= sc;
    ft1 *= sc;
    ft2 *= sc;
    const double ik = 1.0 / (kt + kTiny);
    out->hx[c] = touch ? (slide ? -(ft0 + gt * vt0) * ik : h0) : 0.0;
    out->hy[c] = touch ? (slide ? -(ft1 + gt * vt1) * ik : h1) : 0.0;
    out->hz[c] = touch ? (slide ? -(ft2 + gt * vt2) * ik : h2) : 0.0;
    out->fx[c] = touch ? -fnMag * n0 + ft0 : 0.0;
    out->fy[c] = touch ? -fnMag * n1 + ft1 : 0.0;
    out->fz[c] = touch ? -fnMag * n2 + ft2 : 0.0;
    // n x F_t (eq. 6)
    const double c0 = n1 * ft2 - n2 * ft1, c1 = n2 * ft0 - n0 * ft2, c2 = n0 * ft1 - n1 * ft0;
    double mr0 = 0, mr1 = 0, mr2 = 0;
    if (kRolling) {  // eq. (7), constant torque, w_r projected on the tangent plane
      double wr0 = wi0 - wj0, wr1 = wi1 - wj1, wr2 = wi2 - wj2;
      const double wn = wr0 * n0 + wr1 * n1 + wr2 * n2;
      wr0 -= wn * n0;
      wr1 -= wn * n1;
      wr2 -= wn * n2;
      const double wm2 = wr0 * wr0 + wr1 * wr1 + wr2 * wr2;
      const bool spin = wm2 > 0.0;
      const double scr = spin ? -(kUniform ? u.mur : in->mur[c]) * kn * dn * rStar /
                                    std::sqrt(wm2 + kTiny)
                              : 0.0;
      mr0 = scr * wr0;
      mr1 = scr * wr1;
      mr2 = scr * wr2;
    }
    out->tix[c] = touch ? ri * c0 + mr0 : 0.0;
    out->tiy[c] = touch ? ri * c1 + mr1 : 0.0;
    out->tiz[c] = touch ? ri * c2 + mr2 : 0.0;
    out->tjx[c] = touch ? rj * c0 - mr0 : 0.0;
    out->tjy[c] = touch ? rj * c1 - mr1 : 0.0;
    out->tjz[c] = touch ? rj * c2 - mr2 : 0.0;
    out->ov[c] = dn / rs;
    out->touch[c] = touch ? 1.0 : 0.0;
  }
}

#define DEM_LAW_BLOCK(NAME, UNIFORM, ROLLING)                                                   \
  __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4"))) void NAME(      \
      int n, double dt, const BlockSource& src, const BlockIn* __restrict in,                  \
      const UniformPair& u, BlockOut* __restrict out) {                                        \
    lawBody<UNIFORM, ROLLING>(n, dt, src.X, src.V, src.W, src.ci, src.cj, src.h, in, u, out);  \
  }
DEM_LAW_BLOCK(lawUniformRolling, true, true)
DEM_LAW_BLOCK(lawUniform, true, false)
DEM_LAW_BLOCK(lawPerPairRolling, false, true)
DEM_LAW_BLOCK(lawPerPair, false, false)
#undef DEM_LAW_BLOCK

/// Scatter of the nc packed candidates of one evaluated block: histories back to the block's
/// entries of the inner list (h: the block's first; at: each packed candidate's place in the
/// block), forces and torques onto i and j, contact counts. The candidates of one row i are
/// consecutive: its sums stay in registers. A packed candidate that does not touch adds exact
/// zeros and clears its history. A reaction on a particle of a later thread range (j >= b1) is
/// deferred.
/// @return the number of touching candidates
inline int scatterBlock(int nc, const int* __restrict at, const BlockOut& out,
                        const int* __restrict ci, const int* __restrict cj, int b1,
                        double* __restrict F, double* __restrict T, double* __restrict h,
                        int* __restrict cc, std::vector<Deferred>& def, double& maxOvInOut) {
  int iCur = ci[0];
  double fi0 = 0, fi1 = 0, fi2 = 0, ti0 = 0, ti1 = 0, ti2 = 0;
  int nci = 0, touching = 0;
  double maxOv = maxOvInOut;
  auto closeRow = [&]() {  // the row sums of particle iCur
    F[3 * iCur] += fi0;
    F[3 * iCur + 1] += fi1;
    F[3 * iCur + 2] += fi2;
    T[3 * iCur] += ti0;
    T[3 * iCur + 1] += ti1;
    T[3 * iCur + 2] += ti2;
    cc[iCur] += nci;
  };
  for (int c = 0; c < nc; ++c) {
    const int i = ci[c], j = cj[c];
    if (i != iCur) {
      closeRow();
      fi0 = fi1 = fi2 = ti0 = ti1 = ti2 = 0;
      nci = 0;
      iCur = i;
    }
    h[3 * at[c]] = out.hx[c];
    h[3 * at[c] + 1] = out.hy[c];
    h[3 * at[c] + 2] = out.hz[c];
    const int tc = int(out.touch[c]);
    const double fx = out.fx[c], fy = out.fy[c], fz = out.fz[c];
    fi0 += fx;
    fi1 += fy;
    fi2 += fz;
    ti0 += out.tix[c];
    ti1 += out.tiy[c];
    ti2 += out.tiz[c];
    nci += tc;
    touching += tc;
    if (j < b1) {
      F[3 * j] -= fx;
      F[3 * j + 1] -= fy;
      F[3 * j + 2] -= fz;
      T[3 * j] += out.tjx[c];
      T[3 * j + 1] += out.tjy[c];
      T[3 * j + 2] += out.tjz[c];
      cc[j] += tc;
    } else if (tc) {
      def.push_back(Deferred{j, {-fx, -fy, -fz}, {out.tjx[c], out.tjy[c], out.tjz[c]}});
    }
    maxOv = std::max(maxOv, out.ov[c]);
  }
  closeRow();
  maxOvInOut = maxOv;
  return touching;
}

/// Pairs of the rows of one thread range. Reactions on particles of later ranges are deferred.
/// The inner entries of the range are consecutive; a block is simply entries [e0, e0 + nc).
template <bool kSingleMaterial, bool kMono>
void pairKernel(SystemImpl& s, int range, double dt, std::size_t& contactsOut, double& maxOvOut) {
  double* F = s.f[0].data();
  double* T = s.t[0].data();
  double* H = s.innerH.empty() ? nullptr : s.innerH[0].data();
  const double* R = s.r.data();
  const double* M = s.m.data();
  const int* mat = s.mat.data();
  int* cc = s.contactCount.data();
  const int* J = s.innerJ.data();
  const int* I = s.innerI.data();
  const std::size_t nm = s.materials.size();
  const PairConstants* table = s.pairTable.data();
  const bool rolling = s.settings.rollingModel == "constantTorque";
  constexpr bool kUniform = kSingleMaterial && kMono;
  UniformPair up{};
  if (kUniform) {
    const PairConstants& pc = table[s.monoMaterial * nm + s.monoMaterial];
    up = UniformPair{2 * s.monoRadius, 0.5 * s.monoRadius, 0.5 * s.monoMass,
                     s.monoRadius,     s.monoRadius,      pc.knFactor,
                     pc.ktFactor,      pc.gnFactor,       pc.gtFactor,
                     pc.muS,           pc.muR};
  }
  SystemImpl::PairScratch& ps = s.pairScratch[range];
  if (!ps.in) {
    ps.in = std::make_unique<BlockIn>();
    ps.out = std::make_unique<BlockOut>();
  }
  BlockIn& in = *static_cast<BlockIn*>(ps.in.get());
  BlockOut& out = *static_cast<BlockOut*>(ps.out.get());
  std::size_t contacts = 0;
  double maxOv = 0;
  const int b0 = s.rowBegin[range], b1 = s.rowBegin[range + 1];
  std::vector<Deferred>& def = s.deferred[range];
  def.clear();
  const int eBegin = s.innerStart[b0], eEnd = s.innerStart[b1];
  BlockSource src{s.x[0].data(), s.v[0].data(), s.w[0].data(), nullptr, nullptr, nullptr};
  const double* X = src.X;
  const double rsMono = 2 * s.monoRadius;
  // the pair constants of n candidates (rows ci, partners cj), for several radii or materials
  auto fillPairConstants = [&](int n, const int* ci, const int* cj) {
    for (int c = 0; c < n; ++c) {
      const int i = ci[c], j = cj[c];
      const double ri = R[i], rj = kMono ? ri : R[j];
      const double rs = ri + rj;
      in.rs[c] = rs;
      in.rStar[c] = ri * rj / rs;
      in.mStar[c] = M[i] * M[j] / (M[i] + M[j]);
      in.ri[c] = ri;
      in.rj[c] = rj;
      const PairConstants& pc = table[(kSingleMaterial ? s.monoMaterial : mat[i]) * nm +
                                      (kSingleMaterial ? s.monoMaterial : mat[j])];
      in.kn[c] = pc.knFactor;
      in.kt[c] = pc.ktFactor;
      in.gn[c] = pc.gnFactor;
      in.gt[c] = pc.gtFactor;
      in.mus[c] = pc.muS;
      in.mur[c] = pc.muR;
    }
  };
  // the law on the first n candidates of src
  auto law = [&](int n) {
    if (kUniform) {
      if (rolling)
        lawUniformRolling(n, dt, src, &in, up, &out);
      else
        lawUniform(n, dt, src, &in, up, &out);
    } else {
      if (rolling)
        lawPerPairRolling(n, dt, src, &in, up, &out);
      else
        lawPerPair(n, dt, src, &in, up, &out);
    }
  };
  for (int e0 = eBegin; e0 < eEnd; e0 += kBlock) {
    const int nb = std::min(kBlock, eEnd - e0);
    const int* bi = I + e0;
    const int* bj = J + e0;
    double* hb = H + 3 * std::size_t(e0);
    if (!s.packPairs) {
      // a dense bed: the law on every candidate of the block, in place
      src.ci = bi;
      src.cj = bj;
      src.h = hb;
      if (!kUniform) fillPairConstants(nb, bi, bj);
      law(nb);
      contacts +=
          std::size_t(scatterBlock(nb, in.identity, out, bi, bj, b1, F, T, hb, cc, def, maxOv));
      continue;
    }
    // the candidates that may touch, packed (branch-free: each writes its place, the count
    // moves on where it may touch)
    int nc = 0;
    for (int c = 0; c < nb; ++c) {
      const int i3 = 3 * bi[c], j3 = 3 * bj[c];
      const double rs = kMono ? rsMono : R[bi[c]] + R[bj[c]];
      const double dx = X[j3] - X[i3], dy = X[j3 + 1] - X[i3 + 1], dz = X[j3 + 2] - X[i3 + 2];
      in.at[nc] = c;
      nc += int(dx * dx + dy * dy + dz * dz < kPackReach * rs * rs);
    }
    // every history of the block is cleared; the law's candidates get theirs back below
    const int* at = in.at;
    for (int k = 0; k < nc; ++k) {
      const int c = at[k];
      in.i[k] = bi[c];
      in.j[k] = bj[c];
      in.h[3 * k] = hb[3 * c];
      in.h[3 * k + 1] = hb[3 * c + 1];
      in.h[3 * k + 2] = hb[3 * c + 2];
    }
    std::fill(hb, hb + 3 * nb, 0.0);
    if (nc == 0) continue;
    const int* ci = in.i;
    const int* cj = in.j;
    src.ci = ci;
    src.cj = cj;
    src.h = in.h;
    if (!kUniform) fillPairConstants(nc, ci, cj);
    law(nc);
    contacts += std::size_t(scatterBlock(nc, at, out, ci, cj, b1, F, T, hb, cc, def, maxOv));
  }
  contactsOut = contacts;
  maxOvOut = maxOv;
}

}  // namespace

void evaluateContactBlock(int n, double dt, const double* x, const double* v, const double* w,
                          const int* ci, const int* cj, const double* h,
                          const double* constants, const double* ri, const double* rj,
                          const double* mStar, bool uniform, bool rolling, double* force,
                          double* torqueI, double* torqueJ, double* history, double* touch) {
  auto in = std::make_unique<BlockIn>();
  auto out = std::make_unique<BlockOut>();
  const double* k0 = constants;
  const UniformPair up{ri[0] + rj[0], ri[0] * rj[0] / (ri[0] + rj[0]), mStar[0], ri[0], rj[0],
                       k0[0], k0[1], k0[2], k0[3], k0[4], k0[5]};
  for (int e0 = 0; e0 < n; e0 += kBlock) {
    const int nc = std::min(kBlock, n - e0);
    for (int c = 0; c < nc; ++c) {
      const int e = e0 + c;
      const double* k = constants + 6 * e;
      in->rs[c] = ri[e] + rj[e];
      in->rStar[c] = ri[e] * rj[e] / (ri[e] + rj[e]);
      in->mStar[c] = mStar[e];
      in->ri[c] = ri[e];
      in->rj[c] = rj[e];
      in->kn[c] = k[0];
      in->kt[c] = k[1];
      in->gn[c] = k[2];
      in->gt[c] = k[3];
      in->mus[c] = k[4];
      in->mur[c] = k[5];
    }
    const BlockSource src{x, v, w, ci + e0, cj + e0, h + 3 * e0};
    if (uniform)
      (rolling ? lawUniformRolling : lawUniform)(nc, dt, src, in.get(), up, out.get());
    else
      (rolling ? lawPerPairRolling : lawPerPair)(nc, dt, src, in.get(), up, out.get());
    for (int c = 0; c < nc; ++c) {
      const int e3 = 3 * (e0 + c);
      const double f[3] = {out->fx[c], out->fy[c], out->fz[c]};
      const double ti[3] = {out->tix[c], out->tiy[c], out->tiz[c]};
      const double tj[3] = {out->tjx[c], out->tjy[c], out->tjz[c]};
      const double hh[3] = {out->hx[c], out->hy[c], out->hz[c]};
      for (int a = 0; a < 3; ++a) {
        force[e3 + a] = f[a];
        torqueI[e3 + a] = ti[a];
        torqueJ[e3 + a] = tj[a];
        history[e3 + a] = hh[a];
      }
      touch[e0 + c] = out->touch[c];
    }
  }
}

void SystemImpl::pairRange(int range, double dt, std::size_t& contacts, double& maxOv) {
  contacts = 0;
  maxOv = 0;
  if (nbrJ.empty()) return;
  const bool single = monoMaterial >= 0;
  const bool rolling = settings.rollingModel == "constantTorque";
  // the law is chosen here once per range and step; the pair loop has no run-time switch
  if (mono && single)
    pairKernel<true, true>(*this, range, dt, contacts, maxOv);
  else if (single)
    pairKernel<true, false>(*this, range, dt, contacts, maxOv);
  else if (mono)
    pairKernel<false, true>(*this, range, dt, contacts, maxOv);
  else
    pairKernel<false, false>(*this, range, dt, contacts, maxOv);
  (void)rolling;
}

void SystemImpl::applyDeferred(int range) {
  // reactions computed by earlier ranges on this range's particles, in range order
  const int b0 = rowBegin[range], b1 = rowBegin[range + 1];
  double* F = f[0].data();
  double* T = t[0].data();
  for (int src = 0; src < range; ++src)
    for (const Deferred& d : deferred[src]) {
      if (d.j < b0 || d.j >= b1) continue;
      F[3 * d.j] += d.f[0];
      F[3 * d.j + 1] += d.f[1];
      F[3 * d.j + 2] += d.f[2];
      T[3 * d.j] += d.t[0];
      T[3 * d.j + 1] += d.t[1];
      T[3 * d.j + 2] += d.t[2];
      ++contactCount[d.j];
    }
}

double SystemImpl::forces(double dtHistory, bool kick) {
  // One parallel region: pairs and walls of each row range, a barrier, the deferred reactions
  // and (optionally) the closing half kick of each range. Range r always goes to thread r
  // (static): the same thread integrates and computes the forces of the same rows, so their
  // data stay in its core's caches (handing ranges out dynamically measured 20% slower on 2
  // threads). The deferred reactions are applied in range order: results are deterministic for
  // a given thread count.
  const int nr = int(rowBegin.size()) - 1;
  // pack the candidates while few of the Verlet list's entries touch (from the previous
  // evaluation's count: a restart holds both, and chooses as the continuous run)
  packPairs = settings.contactPacking == "always" ||
              (settings.contactPacking == "auto" &&
               double(stats.contacts) < kPackBelow * double(nbrJ.size()));
  std::vector<std::size_t> pc(nr, 0), wc(nr, 0);
  std::vector<double> po(nr, 0), wo(nr, 0), tp(nr, 0), tw(nr, 0);
  const std::size_t nw = walls.size();
  std::vector<Vec3>& load = wallLoadScratch;  // per range and wall (kept: no allocation)
  load.resize(nr * nw);
#pragma omp parallel num_threads(nThreads)
  {
#pragma omp for schedule(static, 1)
    for (int rg = 0; rg < nr; ++rg) {
      const auto c0 = std::chrono::steady_clock::now();
      pairRange(rg, dtHistory, pc[rg], po[rg]);
      const auto c1 = std::chrono::steady_clock::now();
      wallRange(rg, dtHistory, wc[rg], wo[rg], load.data() + rg * nw);
      const auto c2 = std::chrono::steady_clock::now();
      tp[rg] = std::chrono::duration<double>(c1 - c0).count();
      tw[rg] = std::chrono::duration<double>(c2 - c1).count();
    }
    // (implicit barrier: every range's deferred list is complete)
    double dummy = 0;
#pragma omp for schedule(static, 1)
    for (int rg = 0; rg < nr; ++rg) {
      applyDeferred(rg);
      if (kick) kickRange(rg, Kick::Closing, dummy);
    }
  }
  double tPairs = 0, tWalls = 0;  // mean busy time of a thread
  stats.contacts = 0;
  stats.wallContacts = 0;
  stats.maxOverlapRatio = 0;
  for (int rg = 0; rg < nr; ++rg) {
    tPairs += tp[rg] / nThreads;
    tWalls += tw[rg] / nThreads;
    stats.contacts += pc[rg];
    stats.wallContacts += wc[rg];
    stats.maxOverlapRatio = std::max(stats.maxOverlapRatio, std::max(po[rg], wo[rg]));
  }
  peakOverlap = std::max(peakOverlap, stats.maxOverlapRatio);
  // the walls' loads, summed in range order (deterministic for a given thread count)
  if (wallLoadSum.size() != nw) {
    wallLoadSum.assign(nw, Vec3::Zero());
    wallLoadSamples = 0;
  }
  for (int rg = 0; rg < nr; ++rg)
    for (std::size_t w = 0; w < nw; ++w) wallLoadSum[w] += load[rg * nw + w];
  ++wallLoadSamples;
  timings.pairs += tPairs;
  timings.walls += tWalls;
  return tPairs + tWalls;
}

double SystemImpl::pairElasticEnergy() const {
  // E = integral of k_n dn d(dn) = 8/15 Y* sqrt(R*) dn^(5/2) per contact
  double e = 0;
  const int n = int(size());
  for (int i = 0; i < n && !nbrStart.empty(); ++i)
    for (int k = nbrStart[i]; k < nbrStart[i + 1]; ++k) {
      const int j = nbrJ[k];
      const double dn = r[i] + r[j] - (x[j] - x[i]).norm();
      if (dn <= 0) continue;
      const double rStar = r[i] * r[j] / (r[i] + r[j]);
      e += 8.0 / 15.0 * pair(mat[i], mat[j]).yStar * std::sqrt(rStar) * std::pow(dn, 2.5);
    }
  return e;
}

}  // namespace dem
