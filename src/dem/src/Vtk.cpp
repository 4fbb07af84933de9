/**
 * @file Vtk.cpp
 * @brief Post-processing output: VTK XML PolyData (.vtp) of the particles and .pvd series.
 *
 * The .vtp has one vertex per particle and the point arrays id (Int64), diameter, density,
 * velocity, angularVelocity, force (Float64), contactCount and material (Int32), ASCII, readable by ParaView and
 * python3-vtk9 (vtkXMLPolyDataReader).
 */
#include <cstdio>
#include <fstream>
#include <sstream>

#include "SystemImpl.hpp"

namespace dem {

namespace {
void vecArray(std::ostream& o, const char* name, const std::vector<Vec3>& a, std::size_t n) {
  o << "        <DataArray type=\"Float64\" Name=\"" << name
    << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  char buf[96];
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = a[i];
    std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", p[0], p[1], p[2]);
    o << buf;
  }
  o << "        </DataArray>\n";
}
}  // namespace

void System::writeVtp(const std::string& path) const {
  const SystemImpl& s = *impl_;
  const std::size_t n = s.owned();  // this rank's particles, not its ghosts
  ParticleTable t;
  t.id.assign(s.id.begin(), s.id.begin() + n);
  t.r.assign(s.r.begin(), s.r.begin() + n);
  t.x.assign(s.x.begin(), s.x.begin() + n);
  t.v.assign(s.v.begin(), s.v.begin() + n);
  t.w.assign(s.w.begin(), s.w.begin() + n);
  t.f.assign(s.f.begin(), s.f.begin() + n);
  t.contactCount.assign(s.contactCount.begin(), s.contactCount.begin() + n);
  t.material.assign(s.mat.begin(), s.mat.begin() + n);
  t.density.resize(n);
  for (std::size_t i = 0; i < n; ++i) t.density[i] = s.materials[s.mat[i]].density;
  dem::writeVtp(path, t);
}

void writeVtp(const std::string& path, const ParticleTable& s) {
  std::ofstream o(path);
  if (!o) throw Error("writeVtp: cannot open '" + path + "' for writing");
  const std::size_t n = s.id.size();
  if (s.r.size() != n || s.x.size() != n || s.v.size() != n || s.w.size() != n ||
      s.f.size() != n || s.contactCount.size() != n || s.material.size() != n ||
      s.density.size() != n)
    throw Error("writeVtp: the arrays of the particle table differ in length");
  o << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n"
    << "  <PolyData>\n"
    << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
    << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
    << "      <PointData Scalars=\"diameter\" Vectors=\"velocity\">\n";
  o << "        <DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) o << s.id[i] << "\n";
  o << "        </DataArray>\n";
  o << "        <DataArray type=\"Float64\" Name=\"diameter\" format=\"ascii\">\n";
  char buf[64];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%.9g\n", 2 * s.r[i]);
    o << buf;
  }
  o << "        </DataArray>\n";
  o << "        <DataArray type=\"Float64\" Name=\"density\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%.9g\n", s.density[i]);
    o << buf;
  }
  o << "        </DataArray>\n";
  vecArray(o, "velocity", s.v, n);
  vecArray(o, "angularVelocity", s.w, n);
  vecArray(o, "force", s.f, n);
  o << "        <DataArray type=\"Int32\" Name=\"contactCount\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) o << s.contactCount[i] << "\n";
  o << "        </DataArray>\n";
  o << "        <DataArray type=\"Int32\" Name=\"material\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) o << s.material[i] << "\n";
  o << "        </DataArray>\n";
  o << "      </PointData>\n      <Points>\n";
  o << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = s.x[i];
    std::snprintf(buf, sizeof buf, "%.12g %.12g %.12g\n", p[0], p[1], p[2]);
    o << buf;
  }
  o << "        </DataArray>\n      </Points>\n      <Verts>\n";
  o << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) o << i << "\n";
  o << "        </DataArray>\n";
  o << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) o << i + 1 << "\n";
  o << "        </DataArray>\n      </Verts>\n";
  o << "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  if (!o) throw Error("writeVtp: writing '" + path + "' failed");
}

PvdSeries::PvdSeries(std::string pvdPath) : path_(std::move(pvdPath)) {}

void PvdSeries::add(double time, const std::string& vtpRelativePath) {
  entries_.emplace_back(time, vtpRelativePath);
  std::ofstream o(path_, std::ios::trunc);
  if (!o) throw Error("PvdSeries: cannot write '" + path_ + "'");
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n  <Collection>\n";
  char buf[32];
  for (const auto& e : entries_) {
    std::snprintf(buf, sizeof buf, "%.12g", e.first);
    o << "    <DataSet timestep=\"" << buf << "\" group=\"\" part=\"0\" file=\"" << e.second
      << "\"/>\n";
  }
  o << "  </Collection>\n</VTKFile>\n";
  if (!o) throw Error("PvdSeries: writing '" + path_ + "' failed");
}

}  // namespace dem
