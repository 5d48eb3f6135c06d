#include "scole/model/spacecraft.hpp"

#include <Eigen/SparseCholesky>
#include <cmath>
#include <map>
#include <numeric>

#include "scole/fe/assembly.hpp"
#include "scole/math/skew.hpp"

namespace scole::model {

const PointSpec* ModelSpec::FindPoint(const std::string& n) const {
  for (const auto& p : points)
    if (p.name == n) return &p;
  return nullptr;
}
const SectionSpec* ModelSpec::FindSection(const std::string& n) const {
  for (const auto& s : sections)
    if (s.name == n) return &s;
  return nullptr;
}
const RigidBodySpec* ModelSpec::FindBody(const std::string& n) const {
  for (const auto& b : bodies)
    if (b.name == n) return &b;
  return nullptr;
}

Mat3 MassProperties::InertiaAbout(const Vec3& p) const {
  const Mat3 C = math::Cross(center_of_mass - p);
  return inertia_com - mass * C * C;
}

namespace {

SourceLocation Where(const ModelSpec& s) { return {s.file, 0, 0}; }

Vec3 DefaultReference(const Vec3& axis) {
  const Vec3 z = Vec3::UnitZ();
  return (std::abs(axis.normalized().dot(z)) > 0.9) ? Vec3::UnitX() : z;
}

// Mass properties of the reference body and the point masses it carries.
MassProperties BodyMass(const ModelSpec& spec) {
  const RigidBodySpec& b = *spec.FindBody(spec.reference_body);
  MassProperties mp;
  double m = b.mass;
  Vec3 first = b.mass * b.center_of_mass;
  for (const auto& l : spec.lumped_masses)
    if (l.body == b.name) {
      m += l.mass;
      first += l.mass * spec.FindPoint(l.point)->x;
    }
  mp.mass = m;
  mp.center_of_mass = first / m;
  const Mat3 Cb = math::Cross(b.center_of_mass - mp.center_of_mass);
  mp.inertia_com = b.inertia - b.mass * Cb * Cb;
  for (const auto& l : spec.lumped_masses)
    if (l.body == b.name) {
      const Mat3 C = math::Cross(spec.FindPoint(l.point)->x - mp.center_of_mass);
      mp.inertia_com -= l.mass * C * C;
    }
  return mp;
}

// Mass properties from the 6x6 rigid-body mass about O, [m 1, -m [c x]; m [c x], I_O]
// (RigidBodyMass): c = vee(M6(3:6, 0:3)) / m, I_c = I_O + m [c x]^2.
MassProperties FromRigidMass(const Eigen::Matrix<double, 6, 6>& M6) {
  MassProperties mp;
  mp.mass = M6(0, 0);
  if (mp.mass <= 0) return mp;
  const Mat3 mc = M6.block<3, 3>(3, 0);
  mp.center_of_mass = Vec3(mc(2, 1), mc(0, 2), mc(1, 0)) / mp.mass;
  const Mat3 C = math::Cross(mp.center_of_mass);
  mp.inertia_com = M6.block<3, 3>(3, 3) + mp.mass * C * C;
  mp.inertia_com = 0.5 * (mp.inertia_com + mp.inertia_com.transpose()).eval();
  return mp;
}

}  // namespace

Mat Spacecraft::RigidField(const Vec3& p) const {
  Mat E = Mat::Zero(n_full_, 6);
  auto put = [&](int dof, const Vec3& x) {
    E.block<3, 3>(dof, 0).setIdentity();
    E.block<3, 3>(dof, 3) = -math::Cross(x - p);
    E.block<3, 3>(dof + 3, 3).setIdentity();
  };
  for (int i = 0; i < mesh_.num_nodes(); ++i)
    if (roles_[i] == NodeRole::kBodyAttached || roles_[i] == NodeRole::kAppendage) put(6 * i, mesh_.nodes[i]);
  put(body_dof_, Vec3::Zero());
  return E;
}

MassProperties Spacecraft::Mass() const {
  const Mat E = RigidField(Vec3::Zero());
  return FromRigidMass(E.transpose() * (M_full_ * E));
}

MassProperties Spacecraft::MassOfGroup(const std::string& group) const {
  // Restrict the full mass matrix to the parts of one group, then as Mass().
  int g = -1;
  for (std::size_t i = 0; i < groups_.size(); ++i)
    if (groups_[i] == group) g = static_cast<int>(i);
  if (g < 0) return MassProperties{};
  SpMat Mg(n_full_, n_full_);
  std::vector<Triplet> t;
  for (std::size_t e = 0; e < mesh_.elements.size(); ++e) {
    if (element_group_[e] != g) continue;
    const auto d = fe::ElementDofs(mesh_.elements[e]);
    const fe::Mat12 m = mesh_.elements[e].beam.Mass();
    for (int r = 0; r < 12; ++r)
      for (int c = 0; c < 12; ++c) t.emplace_back(d[r], d[c], m(r, c));
  }
  for (std::size_t k = 0; k < mesh_.point_masses.size(); ++k) {
    if (point_mass_group_[k] != g) continue;
    const auto& p = mesh_.point_masses[k];
    for (int r = 0; r < 3; ++r) t.emplace_back(6 * p.node + r, 6 * p.node + r, p.mass);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) t.emplace_back(6 * p.node + 3 + r, 6 * p.node + 3 + c, p.inertia(r, c));
  }
  if (g == 0)
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) t.emplace_back(body_dof_ + r, body_dof_ + c, body_mass_(r, c));
  Mg.setFromTriplets(t.begin(), t.end());
  Mat E = Mat::Zero(n_full_, 6);
  auto put = [&](int dof, const Vec3& x) {
    E.block<3, 3>(dof, 0).setIdentity();
    E.block<3, 3>(dof, 3) = -math::Cross(x);
    E.block<3, 3>(dof + 3, 3).setIdentity();
  };
  for (int i = 0; i < mesh_.num_nodes(); ++i) put(6 * i, mesh_.nodes[i]);
  put(body_dof_, Vec3::Zero());
  return FromRigidMass(E.transpose() * (Mg * E));
}

Vec Spacecraft::EnergyShares(const Vec& x) const {
  const Vec u = T_ * x;
  Vec share = Vec::Zero(static_cast<int>(groups_.size()));
  for (std::size_t e = 0; e < mesh_.elements.size(); ++e) {
    const auto d = fe::ElementDofs(mesh_.elements[e]);
    fe::Vec12 ue;
    for (int k = 0; k < 12; ++k) ue[k] = u[d[k]];
    share[element_group_[e]] += ue.dot(mesh_.elements[e].beam.Mass() * ue);
  }
  for (std::size_t k = 0; k < mesh_.point_masses.size(); ++k) {
    const auto& p = mesh_.point_masses[k];
    const Vec3 v = u.segment<3>(6 * p.node), w = u.segment<3>(6 * p.node + 3);
    share[point_mass_group_[k]] += p.mass * v.squaredNorm() + w.dot(p.inertia * w);
  }
  const Eigen::Matrix<double, 6, 1> ub = u.segment<6>(body_dof_);
  share[0] += ub.dot(body_mass_ * ub);
  const double total = share.sum();
  return total > 0 ? Vec(share / total) : share;
}

// The steps of building a Spacecraft from its spec (and the suspension's geometry in the
// laboratory): the mesh with its node roles and reporting groups, the FE matrices, the hybrid
// coordinates T and T_def (Eqs. 1b, 20b) and what is built from them.
struct Spacecraft::Assembly {
  const ModelSpec& spec;
  const SuspensionGeometry* susp;
  Spacecraft& sc;
  const RigidBodySpec& body;
  std::map<std::string, int> node_of_point;
  int joint_node = -1, top_node = -1;

  bool IsSuspension(const MemberSpec& m) const {
    if (!spec.suspension) return false;
    for (const auto& n : spec.suspension->members)
      if (n == m.name) return true;
    return false;
  }
  int GroupIndex(const std::string& g) {
    for (std::size_t i = 0; i < sc.groups_.size(); ++i)
      if (sc.groups_[i] == g) return static_cast<int>(i);
    sc.groups_.push_back(g);
    return static_cast<int>(sc.groups_.size()) - 1;
  }
  bool Attached(const std::string& p) const {
    for (const auto& a : body.attached)
      if (a == p) return true;
    return false;
  }
  int NodeOf(const std::string& p) {
    auto it = node_of_point.find(p);
    if (it != node_of_point.end()) return it->second;
    const int n = sc.mesh_.AddNode(spec.FindPoint(p)->x);
    sc.roles_.push_back(Attached(p) ? NodeRole::kBodyAttached : NodeRole::kAppendage);
    node_of_point[p] = n;
    return n;
  }
  void AddMember(const MemberSpec& m, int n1, int n2, NodeRole inner) {
    const fe::BeamSection& sec = spec.FindSection(m.section)->section;
    const Vec3 axis = sc.mesh_.nodes[n2] - sc.mesh_.nodes[n1];
    const Vec3 ref = m.reference ? *m.reference : DefaultReference(axis);
    const int before = sc.mesh_.num_nodes();
    const auto ids = sc.mesh_.AddMember(n1, n2, m.elements * spec.refinement, sec, ref,
                                        static_cast<int>(&m - spec.members.data()));
    for (int i = before; i < sc.mesh_.num_nodes(); ++i) sc.roles_.push_back(inner);
    for (std::size_t k = 0; k < ids.size(); ++k) sc.element_group_.push_back(GroupIndex(m.group));
  }

  // The mesh: members, lumped masses, then the cable between the ceiling and the joint.
  void Mesh() {
    // Reporting groups: the body first, member groups in order of appearance, lumped masses.
    sc.groups_.push_back(body.name);
    for (const auto& m : spec.members)
      if (!IsSuspension(m) || susp) GroupIndex(m.group);
    const int lumped_group = GroupIndex("lumped_masses");
    for (const auto& m : spec.members)
      if (!IsSuspension(m)) AddMember(m, NodeOf(m.from), NodeOf(m.to), NodeRole::kAppendage);
    for (const auto& l : spec.lumped_masses)
      if (l.body.empty()) {
        sc.mesh_.point_masses.push_back({NodeOf(l.point), l.mass, Mat3::Zero()});
        sc.point_mass_group_.push_back(lumped_group);
      }
    if (!susp) return;
    const SuspensionSpec& s = *spec.suspension;
    top_node = sc.mesh_.AddNode(susp->top);
    sc.roles_.push_back(NodeRole::kSupport);
    joint_node = sc.mesh_.AddNode(susp->joint);
    sc.roles_.push_back(NodeRole::kSuspension);
    for (const auto& m : spec.members) {
      if (!IsSuspension(m)) continue;
      const int a = (m.from == s.support.point) ? top_node : joint_node;
      const int b = (m.to == s.support.point) ? top_node : joint_node;
      AddMember(m, a, b, NodeRole::kSuspension);
    }
  }

  // The FE mass (with the reference body's) and stiffness in the full DOFs.
  void FullMatrices() {
    const int nn = sc.mesh_.num_nodes();
    sc.n_full_ = 6 * nn + 6;
    sc.body_dof_ = 6 * nn;
    const MassProperties bm = BodyMass(spec);
    sc.body_mass_ = fe::RigidBodyMass(bm.mass, bm.center_of_mass, bm.inertia_com);
    SpMat Mb(sc.n_full_, sc.n_full_);
    std::vector<Triplet> t;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) t.emplace_back(sc.body_dof_ + r, sc.body_dof_ + c, sc.body_mass_(r, c));
    Mb.setFromTriplets(t.begin(), t.end());
    sc.M_full_ = fe::AssembleMass(sc.mesh_, sc.n_full_) + Mb;
    sc.K_full_ = fe::AssembleStiffness(sc.mesh_, sc.n_full_);
  }

  // Two maps with the same coordinates: T (all motion) and T_def (what strains the members).
  // They differ by the rigid motion of body and appendage.
  struct Maps {
    fe::Reduction T, D;
    int Add() {
      D.Add();
      return T.Add();
    }
    void Set(int dof, int coord, double c, bool deforms) {
      T.Set(dof, coord, c);
      if (deforms) D.Set(dof, coord, c);
    }
  };

  // The laboratory's first coordinates: the cable's translations and rotations (eta), the
  // joint's translation among them. Returns where the joint's translation starts.
  int CableCoordinates(Maps& m) {
    const SuspensionSpec& s = *spec.suspension;
    int first_translation = -1;
    for (int i = 0; i < sc.mesh_.num_nodes(); ++i) {
      if (sc.roles_[i] == NodeRole::kSupport) {
        for (int k = 0; k < 3; ++k)
          if (s.support.free[k]) m.Set(6 * i + 3 + k, m.Add(), 1.0, true);
      } else if (sc.roles_[i] == NodeRole::kSuspension) {
        const int c0 = m.T.num_coords();
        for (int k = 0; k < 3; ++k) m.Set(6 * i + k, m.Add(), 1.0, true);
        if (i == joint_node) first_translation = c0;
        for (int k = 0; k < 3; ++k)
          if (i != joint_node || s.joint.free[k]) m.Set(6 * i + 3 + k, m.Add(), 1.0, true);
      }
    }
    return first_translation;
  }

  // Hybrid coordinates: [R | beta | q] in free space, [eta | beta | q] in the laboratory.
  void Hybrid() {
    const int nn = sc.mesh_.num_nodes();
    Maps m{fe::Reduction(sc.n_full_), fe::Reduction(sc.n_full_)};
    int first_translation = -1;  // coordinates that translate the body: R, or w_B
    if (susp) {
      first_translation = CableCoordinates(m);
      sc.n_eta_ = m.T.num_coords();
      sc.n_first_ = sc.n_eta_;
      sc.pivot_ = susp->joint;
    } else {
      first_translation = m.T.num_coords();
      for (int k = 0; k < 3; ++k) m.Add();
      sc.n_first_ = 3;
      sc.pivot_ = Vec3::Zero();
    }
    const int beta = m.T.num_coords();
    for (int k = 0; k < 3; ++k) m.Add();
    if (susp)  // rotations the joint ties: the cable end turns with the body
      for (int k = 0; k < 3; ++k)
        if (!spec.suspension->joint.free[k]) m.Set(6 * joint_node + 3 + k, beta + k, 1.0, true);
    const int q = m.T.num_coords();
    for (int i = 0; i < nn; ++i)
      if (sc.roles_[i] == NodeRole::kAppendage)
        for (int k = 0; k < 6; ++k) m.Set(6 * i + k, m.Add(), 1.0, true);
    sc.n_q_ = m.T.num_coords() - q;
    // Rigid motion of every body and appendage DOF: translation with the body, rotation beta
    // about the pivot (Eqs. 1b, 20b).
    auto rigid = [&](int dof, const Vec3& x) {
      const Mat3 C = -math::Cross(x - sc.pivot_);
      for (int r = 0; r < 3; ++r) {
        m.Set(dof + r, first_translation + r, 1.0, false);
        for (int c = 0; c < 3; ++c) m.Set(dof + r, beta + c, C(r, c), false);
        m.Set(dof + 3 + r, beta + r, 1.0, false);
      }
    };
    for (int i = 0; i < nn; ++i)
      if (sc.roles_[i] == NodeRole::kAppendage || sc.roles_[i] == NodeRole::kBodyAttached)
        rigid(6 * i, sc.mesh_.nodes[i]);
    rigid(sc.body_dof_, Vec3::Zero());
    sc.T_ = m.T.Matrix();
    sc.T_def_ = m.D.Matrix();
    sc.M_ = sc.T_.transpose() * sc.M_full_ * sc.T_;
    sc.K_ = sc.T_def_.transpose() * sc.K_full_ * sc.T_def_;
    const Mat E3 = sc.RigidField(Vec3::Zero()).leftCols(3);
    const SpMat Pq = sc.T_def_.middleCols(q, sc.n_q_);
    sc.Phi_bar_ = E3.transpose() * (sc.M_full_ * Pq);
  }

  static Spacecraft Build(const ModelSpec& spec, const SuspensionGeometry* susp) {
    Spacecraft sc;
    sc.spec_ = spec;
    sc.suspended_ = susp != nullptr;
    Assembly a{spec, susp, sc, *spec.FindBody(spec.reference_body), {}, -1, -1};
    a.Mesh();
    a.FullMatrices();
    a.Hybrid();
    return sc;
  }
};

long long EstimatedDofs(const ModelSpec& spec) {
  long long nodes = static_cast<long long>(spec.points.size());
  for (const MemberSpec& m : spec.members) nodes += static_cast<long long>(m.elements) * spec.refinement;
  return 6 * nodes;
}

Spacecraft Spacecraft::Build(const ModelSpec& spec, const BuildOptions& opt) {
  if (const long long dofs = EstimatedDofs(spec); dofs > kMaxModelDofs) {
    // Said at the member with the most elements (its line), the refinement in the message.
    const MemberSpec* big = spec.members.empty() ? nullptr : &spec.members.front();
    for (const MemberSpec& m : spec.members)
      if (m.elements > big->elements) big = &m;
    if (!big) throw InputError(Where(spec), "points", "the model would have " + std::to_string(dofs) + " degrees of freedom",
                               "", "at most " + std::to_string(kMaxModelDofs));
    throw InputError(big->where, "members[" + std::to_string(big - spec.members.data()) + "].elements",
                     "the model would have up to " + std::to_string(dofs) +
                         " degrees of freedom (6 per point and per element: every member's elements x mesh.refinement " +
                         std::to_string(spec.refinement) + ")",
                     std::to_string(big->elements),
                     "at most " + std::to_string(kMaxModelDofs) +
                         " degrees of freedom (a larger model needs more memory and time than the sparse factorisations "
                         "of its modes can have): fewer elements or a lower mesh.refinement");
  }
  Spacecraft free = Assembly::Build(spec, nullptr);
  if (!opt.with_suspension) return free;
  if (!spec.suspension)
    throw InputError(Where(spec), "suspension", "the laboratory environment needs a suspension",
                     "", "a 'suspension' section with members, support and joint");
  const SuspensionSpec& s = *spec.suspension;
  // The sagged appendage for a gravity direction in the body frame (linear statics,
  // K_A q0 = Phi_bar^T g: Eq. 28 with beta = 0), and the first mass moment it gives.
  const int q0 = free.q_offset(), nq = free.num_q();
  const SpMat KA = free.K_elastic().block(q0, q0, nq, nq);
  Eigen::SimplicialLDLT<SpMat> ldlt;
  if (nq > 0) ldlt.compute(KA);
  if (nq > 0 && ldlt.info() != Eigen::Success)
    throw InputError(Where(spec), "members", "the appendage stiffness is singular: a member or point is not held by the reference body");
  const MassProperties mp = free.Mass();
  auto sagged_com = [&](const Vec3& g) {
    if (nq == 0) return mp.center_of_mass;
    const Vec q = ldlt.solve(Vec(free.Phi_bar().transpose() * g));
    return Vec3(mp.center_of_mass + free.Phi_bar() * q / mp.mass);
  };
  const Vec3 B_given = spec.FindPoint(s.joint.point)->x;
  const Vec3 top_given = spec.FindPoint(s.support.point)->x;
  const double cable_length = (top_given - B_given).norm();
  SuspensionGeometry geo{};
  const double g = opt.gravity;
  if (s.placement == JointPlacement::kLevel) {
    geo.g_dir = -Vec3::UnitZ();
    const Vec3 c = sagged_com(g * geo.g_dir);
    geo.joint = c - s.joint_height * geo.g_dir;
  } else {
    // Hang from B as given: the gravity direction in the body frame is the one that puts the
    // sagged centre of mass straight below B (fixed point; the sag is small, so a few steps).
    geo.joint = B_given;
    Vec3 dir = -Vec3::UnitZ();
    for (int it = 0; it < 50; ++it) {
      const Vec3 next = (sagged_com(g * dir) - B_given).normalized();
      const double change = (next - dir).norm();
      dir = next;
      if (change < 1e-14) break;
    }
    geo.g_dir = dir;
  }
  geo.top = geo.joint - cable_length * geo.g_dir;
  Spacecraft lab = Assembly::Build(spec, &geo);
  lab.g_dir_ = geo.g_dir;
  return lab;
}

}  // namespace scole::model
