/**
 * @file FineSearch.cpp
 * @brief Fine search: the Verlet neighbour list (half list, pairs i < j within r_i + r_j + skin)
 *        built from the cell lists, the wall near-lists, the transfer of the tangential
 *        histories onto the new list, and the partition of the rows among the threads.
 *
 * The list is rebuilt only when some particle has moved more than half the skin since the last
 * build (Integrator.cpp), so every pair that can touch before the next build is in the list.
 * An inner list (the entries within R_i + R_j + innerSkin, a few % of d) is drawn from it the
 * same way; the contact loop scans only the inner list. Contacts are still visited in the order
 * of the Verlet list, so the inner list changes the cost, never the result.
 */
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "CellGrid.hpp"
#include "SystemImpl.hpp"

namespace dem {

void SystemImpl::classifyParticles() {
  const std::size_t n = size();
  mono = n > 0;
  monoRadius = n > 0 ? r[0] : 0;
  monoMass = n > 0 ? m[0] : 0;
  for (std::size_t i = 0; i < n && mono; ++i) mono = r[i] == monoRadius && m[i] == monoMass;
  monoMaterial = n > 0 ? mat[0] : -1;
  for (std::size_t i = 0; i < n && monoMaterial >= 0; ++i)
    if (mat[i] != monoMaterial) monoMaterial = -1;
}

double SystemImpl::maxRadius() const {
  double rmax = 0;
  for (double ri : r) rmax = std::max(rmax, ri);
  return rmax;
}

void SystemImpl::syncInnerHistory() {
  if (!innerHistoryLive) return;
  const int ne = int(innerK.size());
#pragma omp parallel for schedule(static) num_threads(nThreads)
  for (int e = 0; e < ne; ++e) nbrHist[innerK[e]] = innerH[e];
}

void SystemImpl::rebuildNeighbours() {
  // a blown-up particle (non-finite displacement) forces a rebuild: say so before binning it
  checkFinite("in a neighbour-list rebuild");
  syncInnerHistory();  // the histories of the contact loop go back to the Verlet list
  innerHistoryLive = false;
  int n = int(size());
  // decomposed: the same reach on every rank (the ghosts are chosen with it)
  const double rmax = decomp ? decomp->max(maxRadius()) : maxRadius();
  skin = settings.skinFraction * 2 * rmax;
  runawayReach = 0.5 * skin + 2 * rmax;
  const double cellSize = std::max(2 * rmax + skin, 1e-300);

  NeighbourScratch& sc = nbrScratch;
  // --- optional re-ordering along the cells (memory locality) -------------------------------
  std::vector<int>& newToOld = sc.newToOld;
  newToOld.resize(n);
  std::iota(newToOld.begin(), newToOld.end(), 0);
  const bool reorder =
      settings.reorderEvery > 0 && rebuildsSinceReorder % std::uint64_t(settings.reorderEvery) == 0;
  if (decomp) {
    // ghosts dropped, migration, re-ordering, ghosts fetched (Halo.cpp)
    exchangeHalo(reorder, cellSize, newToOld);
    n = int(size());
  } else if (reorder && n > 1) {
    newToOld = cellOrder(cellSize);
    permute(newToOld);
  }
  ++rebuildsSinceReorder;
  const int nRows = int(nOwned);  // ghosts have no rows: their pairs are in their partners'

  // --- keep the old list for the history transfer (the buffers swap roles each build) -------
  sc.oldStart.swap(nbrStart);
  sc.oldJ.swap(nbrJ);
  sc.oldHist.swap(nbrHist);
  const std::vector<int>& oldStart = sc.oldStart;
  const std::vector<int>& oldJ = sc.oldJ;
  const std::vector<Vec3>& oldHist = sc.oldHist;
  const int oldN = oldStart.empty() ? 0 : int(oldStart.size()) - 1;

  // --- cell lists ----------------------------------------------------------------------------
  CellGrid& g = sc.grid;
  g.build(x, cellSize);
  const int nx = g.nc[0], ny = g.nc[1], nz = g.nc[2];
  // positions and radii in cell order: the three cells kx-1 .. kx+1 of a row are consecutive,
  // so each particle scans 9 contiguous stretches
  std::vector<Vec3>& xs = sc.xs;
  std::vector<double>& rs = sc.rs;
  xs.resize(n);
  rs.resize(n);
#pragma omp parallel for schedule(static) num_threads(nThreads)
  for (int q = 0; q < n; ++q) {
    xs[q] = x[g.items[q]];
    rs[q] = r[g.items[q]];
  }

  // --- one pass: each thread finds the rows of a contiguous chunk into its own buffer ---------
  const int nt = std::max(1, std::min(nThreads, n));
  sc.rowsJ.resize(nt);
  std::vector<int>& count = sc.count;
  count.assign(n + 1, 0);
#pragma omp parallel num_threads(nt)
  {
    const int tid = omp_get_thread_num();
    const int i0 = int(std::int64_t(n) * tid / nt), i1 = int(std::int64_t(n) * (tid + 1) / nt);
    std::vector<int>& buf = sc.rowsJ[tid];
    std::size_t len = 0;
    for (int i = i0; i < i1; ++i) {
      if (i >= nRows) {
        count[i + 1] = 0;
        continue;
      }
      const Vec3 xi = x[i];
      const double ri = r[i];
      const int cx = g.coord(xi[0], 0), cy = g.coord(xi[1], 1), cz = g.coord(xi[2], 2);
      const int kx0 = std::max(cx - 1, 0), kx1 = std::min(cx + 1, nx - 1);
      const std::size_t before = len;
      for (int kz = std::max(cz - 1, 0); kz <= std::min(cz + 1, nz - 1); ++kz)
        for (int ky = std::max(cy - 1, 0); ky <= std::min(cy + 1, ny - 1); ++ky) {
          const int row = (kz * ny + ky) * nx;
          const int q0 = g.start[row + kx0], q1 = g.start[row + kx1 + 1];
          if (buf.size() < len + std::size_t(q1 - q0)) buf.resize(2 * (len + (q1 - q0)) + 64);
          int* out = buf.data() + len;
          int m = 0;
          for (int q = q0; q < q1; ++q) {  // branch-free: write always, keep if near
            const int j = g.items[q];
            const double cut = ri + rs[q] + skin;
            const double d0 = xs[q][0] - xi[0], d1 = xs[q][1] - xi[1], d2 = xs[q][2] - xi[2];
            out[m] = j;
            m += (j > i) & (d0 * d0 + d1 * d1 + d2 * d2 < cut * cut);
          }
          len += std::size_t(m);
        }
      std::sort(buf.begin() + std::ptrdiff_t(before), buf.begin() + std::ptrdiff_t(len));
      count[i + 1] = int(len - before);
    }
  }
  nbrStart.resize(n + 1);
  nbrStart[0] = 0;
  for (int i = 0; i < n; ++i) nbrStart[i + 1] = nbrStart[i] + count[i + 1];
  nbrJ.resize(nbrStart[n]);
  nbrHist.resize(nbrStart[n]);
#pragma omp parallel num_threads(nt)
  {
    const int tid = omp_get_thread_num();
    const int i0 = int(std::int64_t(n) * tid / nt), i1 = int(std::int64_t(n) * (tid + 1) / nt);
    std::copy(sc.rowsJ[tid].begin(), sc.rowsJ[tid].begin() + (nbrStart[i1] - nbrStart[i0]),
              nbrJ.begin() + nbrStart[i0]);
    // history transfer: the pair (i, j) was (oi, oj) in the old list, stored in row min(oi, oj)
    for (int i = i0; i < i1; ++i)
      for (int k2 = nbrStart[i]; k2 < nbrStart[i + 1]; ++k2) {
        nbrHist[k2] = Vec3::Zero();
        const int oi = newToOld[i], oj = newToOld[nbrJ[k2]];
        bool found = false;
        if (oi >= 0 && oj >= 0 && oi < oldN && oj < oldN) {
          const int a = std::min(oi, oj), b = std::max(oi, oj);
          for (int q = oldStart[a]; q < oldStart[a + 1]; ++q)
            if (oldJ[q] == b) {
              // the stored overlap is that of the row particle relative to its partner
              nbrHist[k2] = (a == oi) ? oldHist[q] : Vec3(-oldHist[q]);
              found = true;
              break;
            }
        }
        if (!found && !migratedHistory.empty()) {
          // a pair this rank did not hold: its history came with a migrating particle
          const std::int64_t pi = id[i], pj = id[nbrJ[k2]];
          auto it = migratedHistory.find({pi, pj});
          if (it != migratedHistory.end()) {
            nbrHist[k2] = it->second;
          } else if ((it = migratedHistory.find({pj, pi})) != migratedHistory.end()) {
            nbrHist[k2] = -it->second;
          }
        }
      }
  }

  xRef.resize(n);
#pragma omp parallel for schedule(static) num_threads(nThreads)
  for (int i = 0; i < n; ++i) xRef[i] = x[i];
  migratedHistory.clear();
  classifyParticles();
  buildWallNearLists();
  partitionRows();
  listValid = true;
  innerValid = false;
  ++stats.neighbourRebuilds;
}

void SystemImpl::rebuildInner() {
  syncInnerHistory();
  const int n = int(size());
  innerSkin = innerSkinLength();
  // pass 1: which Verlet entries are within R_i + R_j + innerSkin (one byte each), row counts
  std::vector<std::uint8_t>& keep = nbrScratch.keep;
  keep.resize(nbrStart[n]);
  std::vector<int>& count = nbrScratch.count;
  count.assign(n + 1, 0);
  const double* X = x[0].data();
#pragma omp parallel for schedule(static) num_threads(nThreads)
  for (int i = 0; i < n; ++i) {
    int c = 0;
    const double xi0 = X[3 * i], xi1 = X[3 * i + 1], xi2 = X[3 * i + 2], ri = r[i];
    for (int k = nbrStart[i]; k < nbrStart[i + 1]; ++k) {
      const int j = nbrJ[k];
      const double d0 = X[3 * j] - xi0, d1 = X[3 * j + 1] - xi1, d2 = X[3 * j + 2] - xi2;
      const double cut = ri + r[j] + innerSkin;
      const bool in = d0 * d0 + d1 * d1 + d2 * d2 < cut * cut;
      keep[k] = in;
      c += in;
    }
    count[i + 1] = c;
  }
  innerStart.resize(n + 1);
  innerStart[0] = 0;
  for (int i = 0; i < n; ++i) innerStart[i + 1] = innerStart[i] + count[i + 1];
  innerK.resize(innerStart[n]);
  innerJ.resize(innerStart[n]);
  innerI.resize(innerStart[n]);
  innerH.resize(innerStart[n]);
  // pass 2: the contact loop reads the partner and the history of each candidate from these
  // compact, sequential copies; a pair left out cannot touch before the next build: history 0
#pragma omp parallel for schedule(static) num_threads(nThreads)
  for (int i = 0; i < n; ++i) {
    int q = innerStart[i];
    for (int k = nbrStart[i]; k < nbrStart[i + 1]; ++k)
      if (keep[k]) {
        innerK[q] = k;
        innerJ[q] = nbrJ[k];
        innerI[q] = i;
        innerH[q] = nbrHist[k];
        ++q;
      } else {
        nbrHist[k] = Vec3::Zero();
      }
  }
  innerHistoryLive = true;
  xInner.resize(n);
  double d2 = 0;
#pragma omp parallel for schedule(static) num_threads(nThreads) reduction(max : d2)
  for (int i = 0; i < n; ++i) {
    xInner[i] = x[i];
    d2 = std::max(d2, (x[i] - xRef[i]).squaredNorm());
  }
  innerRefDisp = std::sqrt(d2);
  innerValid = true;
}

void SystemImpl::partitionRows() {
  // ranges balanced on the work per row: its contact candidates (the entries within the inner
  // skin at the positions of the last build, xRef: the bottom of a bed has more of them per
  // Verlet entry than its top), its integration and its wall near-list entries (a wall contact
  // costs about three pair entries: its data are scattered). It depends only on the state of the
  // last build (xRef, the lists), so a restarted run partitions the same way.
  const int nr = nThreads;
  deferred.resize(nr);
  pairScratch.resize(nr);
  const int n = int(nOwned);  // the ghosts are not integrated and have no rows
  rowBegin.assign(nr + 1, n);
  rowBegin[0] = 0;
  if (nr == 1) return;
  const double cut0 = innerSkinLength();
  std::vector<double>& wsum = nbrScratch.weight;
  wsum.assign(n + 1, 0.0);
  for (const auto& wl : walls)
    for (int i : wl.near) wsum[i + 1] += 3.0;
#pragma omp parallel for schedule(static) num_threads(nThreads)
  for (int i = 0; i < n; ++i) {
    int c = 0;
    for (int k = nbrStart[i]; k < nbrStart[i + 1]; ++k) {
      const int j = nbrJ[k];
      const double cut = r[i] + r[j] + cut0;
      c += (xRef[j] - xRef[i]).squaredNorm() < cut * cut;
    }
    wsum[i + 1] += double(c) + 1.5;
  }
  for (int i = 0; i < n; ++i) wsum[i + 1] += wsum[i];
  int row = 0;
  for (int rg = 1; rg < nr; ++rg) {
    const double target = wsum[n] * rg / nr;
    while (row < n && wsum[row] < target) ++row;
    rowBegin[rg] = row;
  }
}

void SystemImpl::buildWallNearLists() {
  const int n = int(nOwned);  // the forces on ghosts are their owners' business
  for (auto& wl : walls) {
    wl.near.clear();
    wl.nearTriStart.clear();
    wl.nearTri.clear();
    if (wl.type == WallType::Stl) {
      if (wl.mesh.bin <= 0) wl.mesh.buildBins(2 * maxRadius() + skin);
      wl.nearTriStart.push_back(0);
    }
    if (wl.type != WallType::Stl) {
      // plane and cylinder: an independent test per particle (in parallel), then in order
      std::vector<std::uint8_t>& isNear = nbrScratch.keep;
      isNear.resize(n);
#pragma omp parallel for schedule(static) num_threads(nThreads)
      for (int i = 0; i < n; ++i) {
        const double reach = r[i] + skin;
        const Vec3& p = x[i];
        bool nearWall;
        if (wl.type == WallType::Plane) {
          const Vec3 d = p - wl.point;
          const double sd = d.dot(wl.normal);
          nearWall = sd < reach &&
                     !(wl.halfExtent > 0 && (d - sd * wl.normal).norm() > wl.halfExtent + reach);
        } else {
          nearWall = !(p[2] < wl.zMin - reach || p[2] > wl.zMax + reach) &&
                     wl.radius - std::hypot(p[0] - wl.cx, p[1] - wl.cy) < reach;
        }
        isNear[i] = nearWall;
      }
      for (int i = 0; i < n; ++i)
        if (isNear[i]) wl.near.push_back(i);
      continue;
    }
    for (int i = 0; i < n; ++i) {
      const double reach = r[i] + skin;
      const Vec3& p = x[i];
      switch (wl.type) {
        case WallType::Plane: {
          const Vec3 d = p - wl.point;
          const double s = d.dot(wl.normal);
          if (s >= reach) break;
          if (wl.halfExtent > 0 && (d - s * wl.normal).norm() > wl.halfExtent + reach) break;
          wl.near.push_back(i);
          break;
        }
        case WallType::Cylinder: {
          if (p[2] < wl.zMin - reach || p[2] > wl.zMax + reach) break;
          const double rho = std::hypot(p[0] - wl.cx, p[1] - wl.cy);
          if (wl.radius - rho >= reach) break;
          wl.near.push_back(i);
          break;
        }
        case WallType::Stl: {
          const TriMesh& M = wl.mesh;
          if ((p.array() < (M.lo.array() - reach)).any() ||
              (p.array() > (M.hi.array() + reach)).any())
            break;
          int b[3];
          for (int d = 0; d < 3; ++d)
            b[d] = std::min(std::max(int(std::floor((p[d] - M.lo[d]) / M.bin)), 0), M.nb[d] - 1);
          const std::size_t before = wl.nearTri.size();
          for (int kz = std::max(b[2] - 1, 0); kz <= std::min(b[2] + 1, M.nb[2] - 1); ++kz)
            for (int ky = std::max(b[1] - 1, 0); ky <= std::min(b[1] + 1, M.nb[1] - 1); ++ky)
              for (int kx = std::max(b[0] - 1, 0); kx <= std::min(b[0] + 1, M.nb[0] - 1); ++kx) {
                const int c = (kz * M.nb[1] + ky) * M.nb[0] + kx;
                for (int q = M.binStart[c]; q < M.binStart[c + 1]; ++q) {
                  const int tr = M.binTri[q];
                  const auto& T = M.tri[tr];
                  if ((closestPointOnTriangle(p, T[0], T[1], T[2]) - p).norm() < reach)
                    wl.nearTri.push_back(tr);
                }
              }
          // a triangle may sit in several bins: keep each once, in a fixed order
          std::sort(wl.nearTri.begin() + before, wl.nearTri.end());
          wl.nearTri.erase(std::unique(wl.nearTri.begin() + before, wl.nearTri.end()),
                           wl.nearTri.end());
          if (wl.nearTri.size() > before) {
            wl.near.push_back(i);
            wl.nearTriStart.push_back(int(wl.nearTri.size()));
          }
          break;
        }
      }
    }
  }
}

}  // namespace dem
