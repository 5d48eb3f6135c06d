#include "scole/model/member_loads.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scole/core/shortest_text.hpp"
#include "scole/fe/assembly.hpp"
#include "scole/fe/quadrature.hpp"

namespace scole::model {
namespace {

// 4-point Gauss-Legendre on [0, 1] (fe/quadrature.hpp): exact to degree 7, so for the products of
// the cubic shapes with a cubic field (degree 6) and for the piece moments (degree 4).
constexpr const double (&kGx)[4] = fe::kGauss4Points;
constexpr const double (&kGw)[4] = fe::kGauss4Weights;

// One element's nodal vectors (12 global DOFs, body components): undeformed positions with zero
// rotations (their interpolation is the straight undeformed axis, exactly), and the elastic
// displacement with its rates.
struct ElementState {
  fe::Vec12 x, u, ud, udd;
};

fe::Vec12 Gather(const Vec& v, const std::array<int, 12>& d) {
  fe::Vec12 e;
  for (int k = 0; k < 12; ++k) e[k] = v[d[k]];
  return e;
}

ElementState StateOf(const Spacecraft& sc, const fe::MeshElement& e, const MotionSample& m) {
  const auto d = fe::ElementDofs(e);
  ElementState s;
  s.x.setZero();
  s.x.segment<3>(0) = sc.mesh().nodes[e.n1];
  s.x.segment<3>(6) = sc.mesh().nodes[e.n2];
  s.u = Gather(m.u, d);
  s.ud = Gather(m.u_dot, d);
  s.udd = Gather(m.u_ddot, d);
  return s;
}

// Absolute acceleration of the material point at xi, body components:
// a_O + alpha x rho + omega x (omega x rho) + 2 omega x u' + u'', rho = b + u.
// With gravity g, a - g: the weight is a distributed load, m (a - g) the d'Alembert load.
Vec3 AccelerationAt(const fe::BeamElement& b, double xi, const ElementState& s, const MotionSample& m,
                    const Vec3& g) {
  const Eigen::Matrix<double, 3, 12> N = b.Shape(xi);
  const Vec3 rho = N * (s.x + s.u);
  const Vec3& w = m.angular_velocity;
  return m.acceleration - g + m.angular_acceleration.cross(rho) + w.cross(w.cross(rho)) +
         2.0 * w.cross(N * s.ud) + N * s.udd;
}

// Angular acceleration about the element axis at xi (rigid plus the linear torsion field):
// what the section's torsional inertia resists (the equations of motion keep only this part).
double TwistAcceleration(const fe::BeamElement& b, double xi, const ElementState& s, const MotionSample& m) {
  const Vec3 ex = b.rotation().row(0).transpose();
  const Vec3 th = (1 - xi) * s.udd.segment<3>(3) + xi * s.udd.segment<3>(9);
  return ex.dot(m.angular_acceleration + th);
}

// The element's end loads P_e = K_e u_e + M_e a_e (+ K_G u_e): the loads its two nodes exert on
// it, global DOF order (force, moment at n1; force, moment at n2). The consistent inertial load
// is int N^T rho_m a ds (exact Gauss) plus the torsional inertia's RotaryMass term.
fe::Vec12 EndLoads(const fe::BeamElement& b, const ElementState& s, const MotionSample& m, const Vec3& g) {
  const double rhoL = b.section().mass_per_length * b.length();
  fe::Vec12 P = b.Stiffness() * s.u;
  for (int k = 0; k < 4; ++k)
    P.noalias() += (rhoL * kGw[k]) * b.Shape(kGx[k]).transpose() * AccelerationAt(b, kGx[k], s, m, g);
  fe::Vec12 r = fe::Vec12::Zero();
  r.segment<3>(3) = m.angular_acceleration + s.udd.segment<3>(3);
  r.segment<3>(9) = m.angular_acceleration + s.udd.segment<3>(9);
  P.noalias() += b.RotaryMass() * r;
  return P;
}

// Force and moment (about the cut point c) that the part beyond the cut at xi exerts on the
// piece [0, xi], body components, by the piece's d'Alembert statics: P1 + F_cut = int rho_m a,
// M1 + (x1 - c) x P1 + M_cut = int (x - c) x rho_m a + int rho_m r^2 (twist acceleration) e_x.
std::pair<Vec3, Vec3> PieceCut(const fe::BeamElement& b, double xi, const ElementState& s, const MotionSample& m,
                               const Vec3& grav, const fe::Vec12& P) {
  const double L = b.length(), rho = b.section().mass_per_length;
  const Vec3 ex = b.rotation().row(0).transpose();
  const Vec3 x1 = s.x.segment<3>(0), c = x1 + xi * L * ex;
  Vec3 F = -P.segment<3>(0);
  Vec3 M = -P.segment<3>(3) - (x1 - c).cross(P.segment<3>(0));
  if (xi <= 0) return {F, M};
  for (int g = 0; g < 4; ++g) {
    const double sg = xi * kGx[g], wg = xi * kGw[g] * L * rho;
    const Vec3 f = wg * AccelerationAt(b, sg, s, m, grav);
    F += f;
    M += (x1 + sg * L * ex - c).cross(f) + (wg * b.section().polar_gyration_sq * TwistAcceleration(b, sg, s, m)) * ex;
  }
  return {F, M};
}

std::string MemberNames(const Spacecraft& sc) {
  std::string names;
  for (const auto& m : sc.spec().members) names += (names.empty() ? "" : ", ") + m.name;
  return names.empty() ? "(none: the structure has no members)" : names;
}

}  // namespace

MemberStation ResolveMemberStation(const Spacecraft& sc, const std::string& member, double at,
                                   const SourceLocation& where, const std::string& key) {
  const auto& members = sc.spec().members;
  const auto it = std::find_if(members.begin(), members.end(), [&](const MemberSpec& m) { return m.name == member; });
  if (it == members.end())
    throw InputError(where, key + ".member", "no member of this name in model '" + sc.spec().name + "'", member,
                     MemberNames(sc));
  const int index = static_cast<int>(it - members.begin());
  const auto& elements = sc.mesh().elements;
  if (std::none_of(elements.begin(), elements.end(), [&](const fe::MeshElement& e) { return e.member == index; }))
    throw InputError(where, key + ".member",
                     "the member is not part of the structure in this environment (a suspension member outside the laboratory)",
                     member, "the members of the structure built for this environment");
  if (!(at >= 0.0 && at <= 1.0))
    throw InputError(where, key + ".at", "a station is a fraction of the member's length from its 'from' end",
                     ShortestText(at), "a number in [0, 1]");
  return {index, at};
}

InertialPreload::InertialPreload(const Spacecraft& sc) {
  const int nf = sc.num_full(), q0 = sc.q_offset(), nq = sc.num_q();
  const int ne = static_cast<int>(sc.mesh().elements.size());
  basis_.assign(12, std::vector<double>(ne, 0.0));
  if (nq == 0) return;
  const SpMat Pq = sc.T_deform().middleCols(q0, nq);
  const SpMat KA = sc.K_elastic().block(q0, q0, nq, nq);
  Eigen::SimplicialLDLT<SpMat> ldlt(KA);
  if (ldlt.info() != Eigen::Success)
    throw NumericalError("member loads: the appendage stiffness is singular", "LDLT_FAILED");
  const SpMat Mmesh = fe::AssembleMass(sc.mesh(), nf);
  Vec pos = Vec::Zero(nf);
  for (int i = 0; i < sc.mesh().num_nodes(); ++i) pos.segment<3>(6 * i) = sc.mesh().nodes[i];
  const Mat E = sc.RigidField(Vec3::Zero());
  // d'Alembert loads of the unit rigid fields: -e_j (a_O), -(e_j x b) (alpha, with the rotary
  // inertia), and -[w x]^2 b for the six products w_k w_l (translational mass only).
  const int pairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  for (int b = 0; b < 12; ++b) {
    Vec load;
    if (b < 6) {
      load = -(Mmesh * E.col(b));
    } else {
      const int k = pairs[b - 6][0], l = pairs[b - 6][1];
      // [w x]^2 = w w^T - |w|^2 1: the coefficient of w_k w_l.
      Mat3 A = Vec3::Unit(k) * Vec3::Unit(l).transpose();
      if (k == l) A -= Mat3::Identity();
      else A += Vec3::Unit(l) * Vec3::Unit(k).transpose();
      load = -fe::AssembleFieldLoads(sc.mesh(), A, pos);
    }
    const Vec us = ldlt.solve(Vec(Pq.transpose() * load));
    basis_[b] = fe::ElementAxialForces(sc.mesh(), Pq * us);
  }
}

std::vector<double> InertialPreload::At(const MotionSample& m) const {
  const Vec3& a = m.acceleration;
  const Vec3& al = m.angular_acceleration;
  const Vec3& w = m.angular_velocity;
  const double c[12] = {a[0],        a[1],        a[2],        al[0],       al[1],       al[2],
                        w[0] * w[0], w[1] * w[1], w[2] * w[2], w[0] * w[1], w[0] * w[2], w[1] * w[2]};
  std::vector<double> N(basis_[0].size(), 0.0);
  for (int b = 0; b < 12; ++b)
    if (c[b] != 0.0)
      for (std::size_t e = 0; e < N.size(); ++e) N[e] += c[b] * basis_[b][e];
  return N;
}

InternalLoads ElementLoads(const Spacecraft& sc, int element, double xi, const MotionSample& sample,
                           const MemberLoadOptions& options) {
  const auto& elements = sc.mesh().elements;
  if (element < 0 || element >= static_cast<int>(elements.size()) || !(xi >= 0.0 && xi <= 1.0))
    throw std::invalid_argument("ElementLoads: element index or xi out of range");
  if (sample.u.size() != sc.num_full() || sample.u_dot.size() != sc.num_full() ||
      sample.u_ddot.size() != sc.num_full())
    throw std::invalid_argument("ElementLoads: the sample's u, u_dot, u_ddot must have size num_full()");
  const std::vector<double>& preload = options.axial_preload;
  if (!preload.empty() && preload.size() != elements.size())
    throw std::invalid_argument("ElementLoads: the preload needs one axial force per mesh element");
  const fe::MeshElement& e = elements[element];
  const fe::BeamElement& b = e.beam;
  const ElementState s = StateOf(sc, e, sample);
  const fe::Vec12 P = EndLoads(b, s, sample, options.gravity);
  auto [F, M] = PieceCut(b, xi, s, sample, options.gravity, P);
  if (!preload.empty() && preload[element] != 0.0) {
    // The preload's end loads, -g1 at xi = 0 and g2 at xi = 1 in the cut's convention,
    // interpolated linearly inside (docs/theory.md Sec. 13).
    const fe::Vec12 g = b.GeometricStiffness(preload[element]) * s.u;
    F += -(1 - xi) * g.segment<3>(0) + xi * g.segment<3>(6);
    M += -(1 - xi) * g.segment<3>(3) + xi * g.segment<3>(9);
  }
  InternalLoads r;
  r.axes = b.rotation();
  r.point = s.x.segment<3>(0) + xi * b.length() * r.axes.row(0).transpose();
  const Vec3 f = r.axes * F, mo = r.axes * M;
  r.axial = f[0];
  r.shear_y = f[1];
  r.shear_z = f[2];
  r.torque = mo[0];
  r.moment_y = mo[1];
  r.moment_z = mo[2];
  return r;
}

InternalLoads MemberLoads(const Spacecraft& sc, const MemberStation& station, const MotionSample& sample,
                          const MemberLoadOptions& options) {
  // The member's elements, in order from its `from` end (fe::Mesh::AddMember).
  std::vector<int> ids;
  const auto& elements = sc.mesh().elements;
  for (std::size_t k = 0; k < elements.size(); ++k)
    if (elements[k].member == station.member) ids.push_back(static_cast<int>(k));
  if (ids.empty() || !(station.at >= 0.0 && station.at <= 1.0))
    throw std::invalid_argument("MemberLoads: the station is not on a member of this structure (ResolveMemberStation)");
  const int n = static_cast<int>(ids.size());
  const double s = station.at * n;
  const int k = std::min(static_cast<int>(std::floor(s)), n - 1);
  return ElementLoads(sc, ids[k], std::clamp(s - k, 0.0, 1.0), sample, options);
}

}  // namespace scole::model
