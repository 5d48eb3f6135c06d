#include "scole/dynamics/inertia_integrals.hpp"

#include <Eigen/SparseCholesky>
#include <array>
#include <vector>

#include "scole/fe/assembly.hpp"
#include "scole/fe/modal.hpp"
#include "scole/fe/quadrature.hpp"
#include "scole/math/skew.hpp"

namespace scole::dynamics {
namespace {

// 4-point Gauss-Legendre on [0, 1] (fe/quadrature.hpp): exact to degree 7, so for the products of
// the cubic shapes with a cubic field (degree 6) and for the piece moments (degree 4).
constexpr const double (&kGx)[4] = fe::kGauss4Points;
constexpr const double (&kGw)[4] = fe::kGauss4Weights;

constexpr int Eps(int i, int k, int l) {
  return (i == k || k == l || i == l) ? 0 : (((k - i + 3) % 3 == 1) ? 1 : -1);
}

}  // namespace

namespace {

// The component mass matrices over the full DOFs (elements + structure point masses):
// M_kl = int Phi_k^T Phi_l dm (k, l the three directions), and the rotary inertia's.
struct ComponentMasses {
  std::array<std::vector<Triplet>, 9> t;
  std::vector<Triplet> rot;
};

ComponentMasses ComponentMassTriplets(const fe::Mesh& mesh) {
  ComponentMasses cm;
  for (const auto& e : mesh.elements) {
    const auto d = fe::ElementDofs(e);
    const double rhoL = e.beam.section().mass_per_length * e.beam.length();
    std::array<fe::Mat12, 9> me;
    for (auto& x : me) x.setZero();
    for (int g = 0; g < 4; ++g) {
      const Eigen::Matrix<double, 3, 12> N = e.beam.Shape(kGx[g]);
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) me[3 * k + l] += (rhoL * kGw[g]) * N.row(k).transpose() * N.row(l);
    }
    for (int kl = 0; kl < 9; ++kl)
      for (int r = 0; r < 12; ++r)
        for (int c = 0; c < 12; ++c)
          if (me[kl](r, c) != 0.0) cm.t[kl].emplace_back(d[r], d[c], me[kl](r, c));
    const fe::Mat12 mr = e.beam.RotaryMass();
    for (int r = 0; r < 12; ++r)
      for (int c = 0; c < 12; ++c)
        if (mr(r, c) != 0.0) cm.rot.emplace_back(d[r], d[c], mr(r, c));
  }
  // A point mass: Phi_k picks translation k of its node, so M_kl has m at (k, l).
  for (const auto& p : mesh.point_masses)
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) cm.t[3 * k + l].emplace_back(6 * p.node + k, 6 * p.node + l, p.mass);
  return cm;
}

// The rigid fields over the full DOFs of the body-fixed nodes: positions b from the pivot
// (the linear position field is exactly the interpolation of nodal positions with zero nodal
// rotations), the rotation field R, the translation field E3.
struct RigidFields {
  Vec pb;
  Mat Rrot, E3;
};

RigidFields RigidFieldsOf(const model::Spacecraft& sc) {
  const fe::Mesh& mesh = sc.mesh();
  const int nf = sc.num_full();
  RigidFields f{Vec::Zero(nf), Mat::Zero(nf, 3), Mat::Zero(nf, 3)};
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    const auto role = sc.roles()[i];
    if (role != model::NodeRole::kAppendage && role != model::NodeRole::kBodyAttached) continue;
    f.pb.segment<3>(6 * i) = mesh.nodes[i] - sc.pivot();
    f.Rrot.block<3, 3>(6 * i + 3, 0).setIdentity();
    f.E3.block<3, 3>(6 * i, 0).setIdentity();
  }
  return f;
}

// The rigid-body sums of appendage and body: m, S_0, J_0, I_0 (Eqs. 9, 27).
void RigidSums(const model::Spacecraft& sc, const RigidFields& f, const SpMat& Mtrans, const SpMat& Mrot,
               InertiaIntegrals& I) {
  const Mat3 m3 = f.E3.transpose() * (Mtrans * f.E3);
  const Vec3 s_app = f.E3.transpose() * (Mtrans * f.pb);
  Mat3 J_app;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) J_app(k, l) = I.c_kl[3 * k + l];
  const model::MassProperties body = sc.MassOfGroup(sc.groups()[0]);
  const Vec3 cb = body.center_of_mass - sc.pivot();
  I.m = body.mass + m3(0, 0);
  I.S0 = body.mass * cb + s_app;
  // int b b^T over the body: m c c^T + (tr(I_c)/2) 1 - I_c (second moment about the centre).
  const Mat3 J_body = body.mass * cb * cb.transpose() +
                      0.5 * body.inertia_com.trace() * Mat3::Identity() - body.inertia_com;
  I.J0 = J_body + J_app;
  I.I0 = I.J0.trace() * Mat3::Identity() - I.J0 + f.Rrot.transpose() * (Mrot * f.Rrot);
}

// Consistent stiffening basis: K_G of the static member forces under the 12 unit inertial
// loads [a_O | w-dot | w_k w_l].
void StiffeningBasis(const model::Spacecraft& sc, const SpMat& Pq, InertiaIntegrals& I) {
  Eigen::SimplicialLDLT<SpMat> ldlt(I.K_A);
  const int pairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  Vec trace_a = I.a_kl[0] + I.a_kl[4] + I.a_kl[8];
  for (int b = 0; b < 12; ++b) {
    Vec load;
    if (b < 3) load = -I.Phi_bar.row(b).transpose();
    else if (b < 6) load = -I.Phi_tilde.row(b - 3).transpose();
    else {
      const int k = pairs[b - 6][0], l = pairs[b - 6][1];
      // sum_kl D_kl a_kl with D = |w|^2 1 - w w^T, the part multiplying w_k w_l.
      load = (k == l) ? Vec(trace_a - I.a_kl[4 * k]) : Vec(-(I.a_kl[3 * k + l] + I.a_kl[3 * l + k]));
    }
    const Vec us = ldlt.solve(load);
    const std::vector<double> N = fe::ElementAxialForces(sc.mesh(), Pq * us);
    I.KG_basis[b] = Pq.transpose() * fe::AssembleGeometricStiffness(sc.mesh(), N, sc.num_full()) * Pq;
  }
}

}  // namespace

InertiaIntegrals ComputeInertiaIntegrals(const model::Spacecraft& sc, bool stiffening_basis) {
  const int nf = sc.num_full();
  const ComponentMasses cm = ComponentMassTriplets(sc.mesh());
  const RigidFields f = RigidFieldsOf(sc);
  const SpMat Pq = sc.T_deform().middleCols(sc.q_offset(), sc.num_q());

  InertiaIntegrals I;
  I.n = sc.num_q();
  SpMat Mrot(nf, nf);
  Mrot.setFromTriplets(cm.rot.begin(), cm.rot.end());
  SpMat Mtrans(nf, nf);
  for (int kl = 0; kl < 9; ++kl) {
    SpMat Mf(nf, nf);
    Mf.setFromTriplets(cm.t[kl].begin(), cm.t[kl].end());
    I.M_kl[kl] = Pq.transpose() * Mf * Pq;
    I.a_kl[kl] = Pq.transpose() * (Mf.transpose() * f.pb);  // int b_k Phi_l: pb^T M_kl Pq
    I.c_kl[kl] = f.pb.dot(Mf * f.pb);
    if (kl % 4 == 0) Mtrans += Mf;
  }
  for (int i = 0; i < 3; ++i) {
    I.W[i] = SpMat(I.n, I.n);
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l)
        if (Eps(i, k, l) != 0) I.W[i] += double(Eps(i, k, l)) * I.M_kl[3 * k + l];
  }
  I.M_A = Pq.transpose() * (Mtrans + Mrot) * Pq;
  I.K_A = sc.K_elastic().block(sc.q_offset(), sc.q_offset(), I.n, I.n);
  RigidSums(sc, f, Mtrans, Mrot, I);
  I.Phi_bar = f.E3.transpose() * (Mtrans * Pq);
  I.Phi_tilde = f.Rrot.transpose() * (Mrot * Pq);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l)
        if (Eps(i, k, l) != 0) I.Phi_tilde.row(i) += double(Eps(i, k, l)) * I.a_kl[3 * k + l].transpose();
  if (I.n > 0 && stiffening_basis) StiffeningBasis(sc, Pq, I);
  else
    for (auto& K : I.KG_basis) K = SpMat(0, 0);
  return I;
}

Mat ClampedAppendageModes(const InertiaIntegrals& ii, int count) {
  const fe::ModalResult r = fe::LowestModes(ii.K_A, ii.M_A, count, -1e-6);
  return r.eigenvectors;
}

Mat ClampedAppendageBasis(const InertiaIntegrals& ii, int count) {
  return fe::LowestModesWholeClusters(ii.K_A, ii.M_A, count, -1e-6).eigenvectors;
}

InertiaIntegrals Project(const InertiaIntegrals& ii, const Mat& X) {
  InertiaIntegrals p = ii;
  p.n = static_cast<int>(X.cols());
  auto proj = [&](const SpMat& M) { return SpMat(Mat(X.transpose() * (M * X)).sparseView()); };
  p.M_A = proj(ii.M_A);
  p.K_A = proj(ii.K_A);
  for (int kl = 0; kl < 9; ++kl) {
    p.M_kl[kl] = proj(ii.M_kl[kl]);
    p.a_kl[kl] = X.transpose() * ii.a_kl[kl];
  }
  for (int i = 0; i < 3; ++i) p.W[i] = proj(ii.W[i]);
  if (ii.KG_basis[0].rows() == ii.n)
    for (int b = 0; b < 12; ++b) p.KG_basis[b] = proj(ii.KG_basis[b]);
  p.Phi_bar = ii.Phi_bar * X;
  p.Phi_tilde = ii.Phi_tilde * X;
  return p;
}

}  // namespace scole::dynamics
