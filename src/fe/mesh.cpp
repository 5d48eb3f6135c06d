#include "scole/fe/mesh.hpp"

namespace scole::fe {

int Mesh::AddNode(const Vec3& x) {
  nodes.push_back(x);
  return num_nodes() - 1;
}

std::vector<int> Mesh::AddMember(int n1, int n2, int count, const BeamSection& section,
                                 const Vec3& reference, int member) {
  std::vector<int> ids;
  const Vec3 a = nodes[n1], b = nodes[n2];
  int prev = n1;
  for (int k = 1; k <= count; ++k) {
    const int next = (k == count) ? n2 : AddNode(a + (b - a) * (double(k) / count));
    elements.push_back({prev, next, member, BeamElement(nodes[prev], nodes[next], section, reference)});
    ids.push_back(static_cast<int>(elements.size()) - 1);
    prev = next;
  }
  return ids;
}

}  // namespace scole::fe
