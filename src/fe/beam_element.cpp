#include "scole/fe/beam_element.hpp"

#include <cassert>
#include <cmath>

#include "scole/math/skew.hpp"

namespace scole::fe {

BeamElement::BeamElement(const Vec3& x1, const Vec3& x2, const BeamSection& section,
                         const Vec3& reference)
    : section_(section) {
  const Vec3 d = x2 - x1;
  length_ = d.norm();
  assert(length_ > 0);
  const Vec3 ex = d / length_;
  Vec3 ey = reference - reference.dot(ex) * ex;
  assert(ey.norm() > 1e-9 * reference.norm());
  ey.normalize();
  const Vec3 ez = ex.cross(ey);
  R_.row(0) = ex;
  R_.row(1) = ey;
  R_.row(2) = ez;
}

namespace {
// Scatter a 4x4 bending block onto DOFs (a, b, c, d) of a 12x12 matrix.
void Put4(Mat12& m, const Eigen::Matrix4d& b, const int (&idx)[4]) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m(idx[i], idx[j]) += b(i, j);
}
void Put2(Mat12& m, double k, int a, int b) {
  m(a, a) += k;
  m(b, b) += k;
  m(a, b) -= k;
  m(b, a) -= k;
}
constexpr int kXY[4] = {1, 5, 7, 11};  // v1, thz1, v2, thz2
constexpr int kXZ[4] = {2, 4, 8, 10};  // w1, thy1, w2, thy2 (thy = -dw/dx)
// In the x-z plane the rotation is thy = -w', so the slope-coupling terms change sign.
Eigen::Matrix4d FlipXZ(Eigen::Matrix4d b) {
  const double s[4] = {1, -1, 1, -1};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) b(i, j) *= s[i] * s[j];
  return b;
}
}  // namespace

Mat12 BeamElement::LocalStiffness() const {
  const double L = length_, L2 = L * L, L3 = L2 * L;
  Mat12 k = Mat12::Zero();
  Put2(k, section_.EA / L, 0, 6);
  Put2(k, section_.GJ / L, 3, 9);
  Eigen::Matrix4d b;
  b << 12, 6 * L, -12, 6 * L, 6 * L, 4 * L2, -6 * L, 2 * L2, -12, -6 * L, 12, -6 * L, 6 * L,
      2 * L2, -6 * L, 4 * L2;
  Put4(k, b * (section_.EI_z / L3), kXY);
  Put4(k, FlipXZ(b) * (section_.EI_y / L3), kXZ);
  return k;
}

Mat12 BeamElement::LocalMass() const {
  const double L = length_, L2 = L * L;
  const double mL = section_.mass_per_length * L;
  Mat12 m = Mat12::Zero();
  // Linear shape functions for axial and torsion: mL/6 [2 1; 1 2].
  auto lin = [&](double c, int a, int b) {
    m(a, a) += 2 * c / 6;
    m(b, b) += 2 * c / 6;
    m(a, b) += c / 6;
    m(b, a) += c / 6;
  };
  lin(mL, 0, 6);
  lin(mL * section_.polar_gyration_sq, 3, 9);
  Eigen::Matrix4d b;
  b << 156, 22 * L, 54, -13 * L, 22 * L, 4 * L2, 13 * L, -3 * L2, 54, 13 * L, 156, -22 * L,
      -13 * L, -3 * L2, -22 * L, 4 * L2;
  b *= mL / 420.0;
  Put4(m, b, kXY);
  Put4(m, FlipXZ(b), kXZ);
  return m;
}

Mat12 BeamElement::LocalGeometricStiffness(double N) const {
  const double L = length_, L2 = L * L;
  Mat12 k = Mat12::Zero();
  Eigen::Matrix4d b;
  b << 36, 3 * L, -36, 3 * L, 3 * L, 4 * L2, -3 * L, -L2, -36, -3 * L, 36, -3 * L, 3 * L, -L2,
      -3 * L, 4 * L2;
  b *= N / (30.0 * L);
  Put4(k, b, kXY);
  Put4(k, FlipXZ(b), kXZ);
  // Twist of fibres at radius r under the preload: (N/L) (I_p/A) with I_p/A = I_xx/m.
  Put2(k, N * section_.polar_gyration_sq / L, 3, 9);
  return k;
}

Mat12 BeamElement::LocalRotaryMass() const {
  const double c = section_.mass_per_length * length_ * section_.polar_gyration_sq / 6.0;
  Mat12 m = Mat12::Zero();
  m(3, 3) = m(9, 9) = 2 * c;
  m(3, 9) = m(9, 3) = c;
  return m;
}

Eigen::Matrix<double, 3, 12> BeamElement::Shape(double xi) const {
  const double L = length_, x2 = xi * xi, x3 = x2 * xi;
  const double H1 = 1 - 3 * x2 + 2 * x3, H2 = L * (xi - 2 * x2 + x3), H3 = 3 * x2 - 2 * x3,
               H4 = L * (x3 - x2);
  Eigen::Matrix<double, 3, 12> N = Eigen::Matrix<double, 3, 12>::Zero();
  N(0, 0) = 1 - xi;
  N(0, 6) = xi;
  N(1, 1) = H1;
  N(1, 5) = H2;
  N(1, 7) = H3;
  N(1, 11) = H4;
  N(2, 2) = H1;
  N(2, 4) = -H2;
  N(2, 8) = H3;
  N(2, 10) = -H4;
  Mat12 T = Mat12::Zero();
  for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = R_;
  return R_.transpose() * N * T;
}

Mat12 BeamElement::ToGlobal(const Mat12& local) const {
  Mat12 T = Mat12::Zero();
  for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = R_;
  return T.transpose() * local * T;
}

double BeamElement::AxialForce(const Vec12& u) const {
  const Vec3 ex = R_.row(0).transpose();
  return section_.EA * (ex.dot(u.segment<3>(6)) - ex.dot(u.segment<3>(0))) / length_;
}

Eigen::Matrix<double, 6, 6> RigidBodyMass(double mass, const Vec3& c, const Mat3& inertia_com) {
  // Kinetic energy of u_P + theta x (x - P): the coupling block is m [c x]^T acting on theta.
  const Mat3 C = math::Cross(c);
  Eigen::Matrix<double, 6, 6> M;
  M.block<3, 3>(0, 0) = mass * Mat3::Identity();
  M.block<3, 3>(0, 3) = -mass * C;          // u = u_P - [c x] theta
  M.block<3, 3>(3, 0) = mass * C;
  M.block<3, 3>(3, 3) = inertia_com - mass * C * C;  // parallel axes: I_P = I_c + m [c x]^T [c x]
  return M;
}

}  // namespace scole::fe
