#pragma once
/// @file mesh.hpp
/// A finite-element mesh: nodes with six DOFs each (full DOF 6*i+k, k = u v w thx thy thz),
/// beam elements, and point masses at nodes. Built once; never changed by analyses.
#include <string>
#include <vector>

#include "scole/fe/beam_element.hpp"

namespace scole::fe {

struct MeshElement {
  int n1 = 0, n2 = 0;  ///< node indices
  int member = 0;      ///< index of the member it was cut from
  BeamElement beam;
};

struct PointMass {
  int node = 0;
  double mass = 0;
  Mat3 inertia = Mat3::Zero();  ///< rotary inertia about the node (may be zero)
};

struct Mesh {
  std::vector<Vec3> nodes;
  std::vector<MeshElement> elements;
  std::vector<PointMass> point_masses;

  int num_nodes() const { return static_cast<int>(nodes.size()); }
  int num_node_dofs() const { return 6 * num_nodes(); }

  /// Adds a node and returns its index.
  int AddNode(const Vec3& x);
  /// Cuts the straight member n1 -> n2 into `count` equal elements; returns the element indices.
  std::vector<int> AddMember(int n1, int n2, int count, const BeamSection& section,
                             const Vec3& reference, int member);
};

}  // namespace scole::fe
