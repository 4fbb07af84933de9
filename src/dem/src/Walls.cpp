/**
 * @file Walls.cpp
 * @brief Walls (plane with optional bounds, inside of a finite vertical cylinder, triangulated
 *        STL surface) and the particle-wall contact law.
 *
 * A particle-wall contact uses the same Hertz-Mindlin law as a pair (law::hertzMindlin,
 * ContactLaw.hpp, eqs. 4-7, Table 1) with the wall's own material in the mixing rules, R* = R_particle, m* = m_particle and
 * a wall at rest. The tangential overlap is stored per particle per wall. An STL wall gives at
 * most one contact per particle: the closest point of the surface (no double counting at edges
 * and vertices); it is two-sided. Each thread handles the near-list entries of its own row range
 * (SystemImpl::forces in ContactForce.cpp).
 */
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "ContactLaw.hpp"
#include "SystemImpl.hpp"

namespace dem {

namespace {

/// Overlap and unit normal (particle -> wall) of particle i against wall wl; dn <= 0: no contact.
inline void wallGeometry(const Wall& wl, const SystemImpl& s, int k, int i, double& dn, Vec3& n) {
  const Vec3& p = s.x[i];
  const double ri = s.r[i];
  dn = -1;
  switch (wl.type) {
    case WallType::Plane: {
      const Vec3 d = p - wl.point;
      const double sd = d.dot(wl.normal);
      if (wl.halfExtent > 0 && (d - sd * wl.normal).squaredNorm() > wl.halfExtent * wl.halfExtent)
        return;
      dn = ri - sd;
      n = -wl.normal;
      return;
    }
    case WallType::Cylinder: {
      if (p[2] < wl.zMin || p[2] > wl.zMax) return;
      const double ex = p[0] - wl.cx, ey = p[1] - wl.cy;
      const double rho = std::sqrt(ex * ex + ey * ey);
      if (rho <= 0) return;
      dn = ri - (wl.radius - rho);
      n = Vec3(ex / rho, ey / rho, 0.0);
      return;
    }
    case WallType::Stl: {
      double best = 1e300;
      Vec3 q = Vec3::Zero();
      for (int a = wl.nearTriStart[k]; a < wl.nearTriStart[k + 1]; ++a) {
        const auto& T = wl.mesh.tri[wl.nearTri[a]];
        const Vec3 c = closestPointOnTriangle(p, T[0], T[1], T[2]);
        const double d2 = (c - p).squaredNorm();
        if (d2 < best) {
          best = d2;
          q = c;
        }
      }
      const double d = std::sqrt(best);
      if (!(d > 0)) return;
      dn = ri - d;
      n = (q - p) / d;
      return;
    }
  }
}

template <bool kRolling>
void wallKernel(SystemImpl& s, Wall& wl, int k0, int k1, double dt, std::size_t& cnt, double& mo,
                Vec3& load) {
  const PairConstants* table = s.pairTable.data();
  const std::size_t nm = s.materials.size();
  const int* near = wl.near.data();
  for (int k = k0; k < k1; ++k) {
    const int i = near[k];
    {  // the near particles are spread over the whole storage: fetch a few entries ahead
      const int ip = near[std::min(k + 8, k1 - 1)];
      __builtin_prefetch(s.x[ip].data());
      __builtin_prefetch(s.v[ip].data());
      __builtin_prefetch(s.w[ip].data());
      __builtin_prefetch(s.r.data() + ip);
      __builtin_prefetch(s.m.data() + ip);
      __builtin_prefetch(s.mat.data() + ip);
      __builtin_prefetch(s.f[ip].data(), 1);
      __builtin_prefetch(s.t[ip].data(), 1);
      __builtin_prefetch(s.contactCount.data() + ip, 1);
      __builtin_prefetch(wl.history[ip].data(), 1);
    }
    double dn;
    Vec3 n;
    wallGeometry(wl, s, k, i, dn, n);
    Vec3& h = wl.history[i];
    if (!(dn > 0)) {
      if (h[0] != 0.0 || h[1] != 0.0 || h[2] != 0.0) h.setZero();
      continue;
    }
    const PairConstants& pc = table[s.mat[i] * nm + wl.material];
    const double ri = s.r[i], mi = s.m[i];
    const Vec3 u = s.v[i] + (ri * s.w[i]).cross(n);  // contact-point velocity, wall at rest
    // the law of ContactLaw.hpp with R* = R_i, m* = m_i and the wall at rest
    const law::ContactResult c =
        law::hertzMindlin(pc.knFactor, pc.ktFactor, pc.gnFactor, pc.gtFactor, pc.muS, pc.muR, ri,
                          mi, ri, 0.0, dn, n, u, s.w[i], h, dt, kRolling);
    h = c.history;
    s.f[i] += c.force;
    load -= c.force;
    s.t[i] += c.torqueI;
    ++s.contactCount[i];
    ++cnt;
    mo = std::max(mo, dn / (2 * ri));
  }
}

}  // namespace

void SystemImpl::wallRange(int range, double dt, std::size_t& contacts, double& maxOv,
                           Vec3* load) {
  // the near-lists are sorted by particle: this range's entries are one contiguous block
  contacts = 0;
  maxOv = 0;
  const int b0 = rowBegin[range], b1 = rowBegin[range + 1];
  const bool rolling = settings.rollingModel == "constantTorque";
  for (std::size_t w = 0; w < walls.size(); ++w) {
    Wall& wl = walls[w];
    load[w].setZero();
    const int k0 = int(std::lower_bound(wl.near.begin(), wl.near.end(), b0) - wl.near.begin());
    const int k1 = int(std::lower_bound(wl.near.begin(), wl.near.end(), b1) - wl.near.begin());
    if (rolling)
      wallKernel<true>(*this, wl, k0, k1, dt, contacts, maxOv, load[w]);
    else
      wallKernel<false>(*this, wl, k0, k1, dt, contacts, maxOv, load[w]);
  }
}

double SystemImpl::wallElasticEnergy() const {
  double e = 0;
  for (const auto& wl : walls)
    for (int k = 0; k < int(wl.near.size()); ++k) {
      const int i = wl.near[k];
      double dn;
      Vec3 n;
      wallGeometry(wl, *this, k, i, dn, n);
      if (dn > 0)
        e += 8.0 / 15.0 * pair(mat[i], wl.material).yStar * std::sqrt(r[i]) * std::pow(dn, 2.5);
    }
  return e;
}

void SystemImpl::checkWalls() const {
  auto where = [&](std::size_t i) {
    std::ostringstream o;
    o << "particle id " << id[i] << " at (" << x[i][0] << ", " << x[i][1] << ", " << x[i][2] << ")";
    return o.str();
  };
  for (std::size_t i = 0; i < owned(); ++i)
    for (const auto& wl : walls) {
      if (wl.type == WallType::Plane) {
        const Vec3 d = x[i] - wl.point;
        const double sd = d.dot(wl.normal);
        if (wl.halfExtent > 0 && (d - sd * wl.normal).norm() > wl.halfExtent) continue;
        if (sd < 0) {
          std::ostringstream o;
          o << where(i) << " lies outside the walls: it is behind plane wall '" << wl.name
            << "' by " << -sd << " m (overlap larger than its radius " << r[i] << " m)";
          throw Error(o.str());
        }
      } else if (wl.type == WallType::Cylinder) {
        if (x[i][2] < wl.zMin || x[i][2] > wl.zMax) continue;
        const double rho = std::hypot(x[i][0] - wl.cx, x[i][1] - wl.cy);
        if (rho > wl.radius) {
          std::ostringstream o;
          o << where(i) << " lies outside the walls: outside cylinder wall '" << wl.name
            << "' (distance from the axis " << rho << " m > radius " << wl.radius << " m)";
          throw Error(o.str());
        }
      }
    }
}

// ---------------------------------------------------------------------------------------------
// Triangles
// ---------------------------------------------------------------------------------------------
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Voronoi-region walk over the vertices, edges and face of the triangle.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double den = 1.0 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

void TriMesh::buildBins(double binSize) {
  lo = Vec3::Constant(1e300);
  hi = Vec3::Constant(-1e300);
  for (const auto& T : tri)
    for (const auto& p : T) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  bin = binSize;
  for (;;) {
    for (int d = 0; d < 3; ++d) nb[d] = std::max(1, int(std::floor((hi[d] - lo[d]) / bin)) + 1);
    if (double(nb[0]) * nb[1] * nb[2] <= 4e6) break;
    bin *= 1.5;
  }
  const std::size_t nBins = std::size_t(nb[0]) * nb[1] * nb[2];
  std::vector<std::vector<int>> lists(nBins);
  for (std::size_t k = 0; k < tri.size(); ++k) {
    Vec3 tl = tri[k][0].cwiseMin(tri[k][1]).cwiseMin(tri[k][2]);
    Vec3 th = tri[k][0].cwiseMax(tri[k][1]).cwiseMax(tri[k][2]);
    int b0[3], b1[3];
    for (int d = 0; d < 3; ++d) {
      b0[d] = std::min(std::max(int(std::floor((tl[d] - lo[d]) / bin)), 0), nb[d] - 1);
      b1[d] = std::min(std::max(int(std::floor((th[d] - lo[d]) / bin)), 0), nb[d] - 1);
    }
    for (int z = b0[2]; z <= b1[2]; ++z)
      for (int y = b0[1]; y <= b1[1]; ++y)
        for (int x = b0[0]; x <= b1[0]; ++x) lists[(z * nb[1] + y) * nb[0] + x].push_back(int(k));
  }
  binStart.assign(nBins + 1, 0);
  binTri.clear();
  for (std::size_t c = 0; c < nBins; ++c) {
    binTri.insert(binTri.end(), lists[c].begin(), lists[c].end());
    binStart[c + 1] = int(binTri.size());
  }
}

std::vector<std::array<Vec3, 3>> readStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("STL wall: cannot open file '" + path + "'");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::array<Vec3, 3>> tris;
  const bool ascii = data.compare(0, 5, "solid") == 0 && data.find("facet") != std::string::npos &&
                     data.find("vertex") != std::string::npos;
  if (ascii) {
    std::istringstream s(data);
    std::string word;
    std::array<Vec3, 3> T;
    int nv = 0;
    while (s >> word) {
      if (word == "vertex") {
        double a, b, c;
        if (!(s >> a >> b >> c)) throw Error("STL wall '" + path + "': bad vertex line");
        if (nv < 3) T[nv] = Vec3(a, b, c);
        ++nv;
      } else if (word == "endfacet") {
        if (nv != 3) throw Error("STL wall '" + path + "': a facet without 3 vertices");
        tris.push_back(T);
        nv = 0;
      }
    }
  } else {
    if (data.size() < 84) throw Error("STL wall '" + path + "': file too short for binary STL");
    std::uint32_t n;
    std::memcpy(&n, data.data() + 80, 4);
    if (data.size() < 84 + std::size_t(n) * 50)
      throw Error("STL wall '" + path + "': binary STL truncated");
    for (std::uint32_t k = 0; k < n; ++k) {
      const char* p = data.data() + 84 + std::size_t(k) * 50 + 12;
      std::array<Vec3, 3> T;
      for (int v = 0; v < 3; ++v) {
        float c[3];
        std::memcpy(c, p + 12 * v, 12);
        T[v] = Vec3(c[0], c[1], c[2]);
      }
      tris.push_back(T);
    }
  }
  if (tris.empty()) throw Error("STL wall '" + path + "': no triangles");
  return tris;
}

}  // namespace dem
