#pragma once
/// @file vtk_series.hpp
/// Deformation histories for ParaView: a VTK XML PolyData file (.vtp, ASCII) per output
/// time and a ParaView collection (.pvd) indexing them by time. Produces file contents as
/// strings; the caller writes them, all or nothing (io::AtomicOutputs).
#include <string>
#include <utility>
#include <vector>

#include "scole/core/types.hpp"

namespace scole::render {

/// The structure's undeformed geometry: node positions and members (chains of node
/// indices, written as VTK polylines).
struct VtkGeometry {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> lines;
};

/// One .vtp: the undeformed points, the lines, and the point-data vector field
/// "displacement" (one Vec3 per point; ParaView's Warp By Vector draws the deformed shape).
/// Numbers are written in the shortest form that reads back exactly. Throws InputError for
/// a displacement count different from the point count or a line index out of range.
std::string VtpFile(const VtkGeometry& geometry, const std::vector<Vec3>& displacement);

/// One frame of a series: time [s] and the displacement of every point.
struct VtkFrame {
  double time = 0;
  std::vector<Vec3> displacement;
};

/// The whole series as (file name, contents): "<stem>_0000.vtp", "<stem>_0001.vtp", ...
/// (four digits at least) and last "<stem>.pvd", whose DataSet entries carry timestep="t"
/// and file="<stem>_NNNN.vtp" (relative, so the directory can move).
std::vector<std::pair<std::string, std::string>> VtkSeries(const std::string& stem,
                                                           const VtkGeometry& geometry,
                                                           const std::vector<VtkFrame>& frames);

}  // namespace scole::render
