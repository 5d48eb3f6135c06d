#include "scole/render/vtk_series.hpp"

#include <charconv>
#include <cmath>

#include "scole/core/error.hpp"

namespace scole::render {
namespace {

// Shortest text that reads back as the same double.
void AppendNumber(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void AppendVectors(std::string& out, const std::vector<Vec3>& v) {
  for (const Vec3& p : v) {
    out += "          ";
    for (int k = 0; k < 3; ++k) {
      AppendNumber(out, p[k]);
      out += k < 2 ? ' ' : '\n';
    }
  }
}

void CheckFinite(const std::vector<Vec3>& v, const char* key) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!v[i].allFinite())
      throw InputError({}, key, "non-finite value at point " + std::to_string(i));
}

}  // namespace

std::string VtpFile(const VtkGeometry& geometry, const std::vector<Vec3>& displacement) {
  const std::size_t n = geometry.points.size();
  if (displacement.size() != n)
    throw InputError({}, "displacement", "one displacement per point needed",
                     std::to_string(displacement.size()), std::to_string(n));
  CheckFinite(geometry.points, "points");
  CheckFinite(displacement, "displacement");
  std::string connectivity, offsets;
  long long offset = 0;
  for (std::size_t l = 0; l < geometry.lines.size(); ++l) {
    const std::vector<int>& line = geometry.lines[l];
    if (line.size() < 2)
      throw InputError({}, "lines[" + std::to_string(l) + "]", "a line needs 2 or more points");
    connectivity += "          ";
    for (int i : line) {
      if (i < 0 || std::size_t(i) >= n)
        throw InputError({}, "lines[" + std::to_string(l) + "]", "point index out of range",
                         std::to_string(i), "0 to " + std::to_string(n) + " - 1");
      connectivity += std::to_string(i) + ' ';
    }
    connectivity.back() = '\n';
    offset += static_cast<long long>(line.size());
    offsets += "          " + std::to_string(offset) + '\n';
  }

  std::string s;
  s += "<?xml version=\"1.0\"?>\n";
  s += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  s += "  <PolyData>\n";
  s += "    <Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"0\" NumberOfLines=\"" +
       std::to_string(geometry.lines.size()) + "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  s += "      <PointData Vectors=\"displacement\">\n";
  s += "        <DataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  AppendVectors(s, displacement);
  s += "        </DataArray>\n";
  s += "      </PointData>\n";
  s += "      <Points>\n";
  s += "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  AppendVectors(s, geometry.points);
  s += "        </DataArray>\n";
  s += "      </Points>\n";
  s += "      <Lines>\n";
  s += "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n" + connectivity;
  s += "        </DataArray>\n";
  s += "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n" + offsets;
  s += "        </DataArray>\n";
  s += "      </Lines>\n";
  s += "    </Piece>\n";
  s += "  </PolyData>\n";
  s += "</VTKFile>\n";
  return s;
}

std::vector<std::pair<std::string, std::string>> VtkSeries(const std::string& stem,
                                                           const VtkGeometry& geometry,
                                                           const std::vector<VtkFrame>& frames) {
  if (stem.empty() || stem.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                             "0123456789_-.") != std::string::npos)
    throw InputError({}, "stem", "not a plain file name", stem, "letters, digits, '_', '-', '.'");
  std::vector<std::pair<std::string, std::string>> files;
  std::string pvd = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double t = frames[i].time;
    if (!std::isfinite(t) || (i > 0 && !(t > frames[i - 1].time)))
      throw InputError({}, "frames[" + std::to_string(i) + "].time", "times must be finite and increasing",
                       std::to_string(t));
    std::string number = std::to_string(i);
    if (number.size() < 4) number.insert(0, 4 - number.size(), '0');
    const std::string name = stem + "_" + number + ".vtp";
    files.emplace_back(name, VtpFile(geometry, frames[i].displacement));
    pvd += "    <DataSet timestep=\"";
    AppendNumber(pvd, t);
    pvd += "\" group=\"\" part=\"0\" file=\"" + name + "\"/>\n";
  }
  pvd += "  </Collection>\n</VTKFile>\n";
  files.emplace_back(stem + ".pvd", std::move(pvd));
  return files;
}

}  // namespace scole::render
