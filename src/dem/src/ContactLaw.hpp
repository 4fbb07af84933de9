/**
 * @file ContactLaw.hpp
 * @brief The contact law, written once as plain scalar code: Hertz-Mindlin with tangential
 *        history, Coulomb limit and constant-torque rolling friction (paper sec. 2.1,
 *        eqs. 4-7, Table 1).
 *
 * Used as it is by the particle-wall contacts (Walls.cpp) and as the reference of the
 * vectorised block kernel of the particle pairs (ContactForce.cpp, lawBody): test_contact
 * checks that kernel against this function contact by contact, so a change of the law made
 * in one place and not the other fails the tests.
 *
 * For a contact of particle i with j (a particle, or a wall at rest):
 *   n     unit normal from i towards j, dn > 0 the overlap
 *   u     relative velocity at the contact, v_i - v_j + (R_i w_i + R_j w_j) x n
 *   wRel  relative spin w_i - w_j (rolling friction)
 *   h     the stored tangential overlap
 *   k_n = knFactor sqrt(R* dn), k_t = ktFactor sqrt(R* dn),
 *   gamma_n = gnFactor sqrt(m* sqrt(R* dn)), gamma_t likewise          (Table 1)
 *   F_n,i = -(k_n dn + gamma_n vn) n                                    (eq. 4)
 *   h'    = h projected onto the tangent plane + v_t dt
 *   F_t,i = -k_t h' - gamma_t v_t, limited to mu_s |F_n|; when limited, h' = -(F_t +
 *           gamma_t v_t)/k_t so the spring stays on the Coulomb cone     (eqs. 4, 5)
 *   M_i   = R_i n x F_t,i + M_r,   M_j = R_j n x F_t,i - M_r            (eq. 6)
 *   M_r   = -mu_r k_n dn R* w_r/|w_r|, w_r = wRel on the tangent plane  (eq. 7)
 */
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "dem/System.hpp"

namespace dem {
namespace law {

/// What one contact gives: the force on i (the reaction on j is its negative), the torques on
/// i and j, the new tangential overlap, and whether the Coulomb limit was reached.
struct ContactResult {
  Vec3 force = Vec3::Zero();
  Vec3 torqueI = Vec3::Zero();
  Vec3 torqueJ = Vec3::Zero();
  Vec3 history = Vec3::Zero();
  bool sliding = false;
};

/// The law for one touching contact (dn > 0), in the notation above. knFactor .. gtFactor,
/// muS and muR are the pair's constants (PairConstants); rStar = R_i R_j/(R_i + R_j) and
/// mStar = m_i m_j/(m_i + m_j) (a wall: R_i and m_i).
inline ContactResult hertzMindlin(double knFactor, double ktFactor, double gnFactor,
                                  double gtFactor, double muS, double muR, double rStar,
                                  double mStar, double ri, double rj, double dn, const Vec3& n,
                                  const Vec3& u, const Vec3& wRel, const Vec3& h, double dt,
                                  bool rolling) {
  ContactResult r;
  const double vn = u.dot(n);
  const Vec3 vt = u - vn * n;
  const double sq = std::sqrt(rStar * dn);
  const double q = std::sqrt(mStar * sq);
  const double kn = knFactor * sq, kt = ktFactor * sq;
  const double gn = gnFactor * q, gt = gtFactor * q;
  const double fnMag = kn * dn + gn * vn;  // > 0: repulsive
  Vec3 hNew = h - h.dot(n) * n + vt * dt;
  Vec3 ft = -kt * hNew - gt * vt;
  const double lim = muS * std::fabs(fnMag);
  const double ft2 = ft.squaredNorm();
  if (ft2 > lim * lim) {
    ft *= lim / std::sqrt(ft2);
    hNew = -(ft + gt * vt) / kt;
    r.sliding = true;
  }
  r.force = -fnMag * n + ft;
  r.history = hNew;
  const Vec3 lever = n.cross(ft);
  Vec3 mr = Vec3::Zero();
  if (rolling) {
    Vec3 wr = wRel - wRel.dot(n) * n;
    const double wm = wr.norm();
    if (wm > 0) mr = -(muR * kn * dn * rStar / wm) * wr;
  }
  r.torqueI = ri * lever + mr;
  r.torqueJ = rj * lever - mr;
  return r;
}

}  // namespace law

/// The vectorised block kernel of ContactForce.cpp on caller-given contacts, for the test that
/// compares it with law::hertzMindlin: contact c is between rows ci[c] and cj[c] of the packed
/// x, v, w arrays (3 doubles each) with stored overlap h[3c..3c+2], pair constants
/// constants[6c..6c+5] (knFactor, ktFactor, gnFactor, gtFactor, muS, muR), radii ri/rj and
/// reduced mass mStar per contact (R* = ri rj/(ri + rj)). uniform: evaluate
/// with the single-radius single-material path (the constants, radii and mass of contact 0 for
/// all). Outputs per contact: force on i, torques on i and j, new history (3 each), touch
/// (1 or 0). Not part of the engine's interface.
void evaluateContactBlock(int n, double dt, const double* x, const double* v, const double* w,
                          const int* ci, const int* cj, const double* h,
                          const double* constants, const double* ri, const double* rj,
                          const double* mStar, bool uniform, bool rolling, double* force,
                          double* torqueI, double* torqueJ, double* history, double* touch);

}  // namespace dem
