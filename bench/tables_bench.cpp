// Tables 5-6 of the paper (eigenvalues frozen along the 180-degree roll, M_max = 60 lb-ft):
// ours, quasi-modal (n = 20) and full FE order, conventional and consistent stiffening, beside
// the paper's printed numbers with their column scales decoded; and the time each takes.
// Run: build/bench/scole_tables_bench (results in docs/tables-5-6.md and docs/performance.md).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "scole/dynamics/first_order.hpp"
#include "scole/dynamics/inertia_integrals.hpp"
#include "scole/maneuver/profile.hpp"
#include "scole/sim/scenario.hpp"

namespace {

using namespace scole;
constexpr double kTimes[12] = {0.0, 0.35, 0.70, 1.05, 1.40, 1.75, 2.10, 2.45, 2.80, 3.15, 3.50, 3.85};
// Table 6, as printed (Hz) with the header scales decoded: modes 3 (x10^2), 4-7 (x10) are
// divided by their factor, mode 12 (x10^-1) multiplied by 10. Modes 1-2 print 0.00 throughout.
constexpr double kPaperF[12][10] = {
    {0, 0, 0, 0, 0.956, 1.02, 2.86, 4.12, 7.14, 11.8},
    {0.0691, 0.083, 0.129, 0.142, 0.956, 1.02, 2.86, 4.12, 7.14, 11.8},
    {0.0204, 0.055, 0.164, 0.194, 0.954, 1.03, 2.86, 4.13, 7.14, 11.8},
    {0.0272, 0.003, 0.200, 0.245, 0.951, 1.03, 2.86, 4.14, 7.14, 11.8},
    {0.0000, 0.081, 0.238, 0.296, 0.948, 1.04, 2.86, 4.15, 7.14, 11.8},
    {0.0239, 0.132, 0.278, 0.035, 0.945, 1.05, 2.86, 4.17, 7.15, 11.8},
    {0.0379, 0.149, 0.276, 0.344, 0.944, 1.05, 2.86, 4.17, 7.15, 11.8},
    {0.0048, 0.091, 0.245, 0.305, 0.947, 1.04, 2.86, 4.15, 7.14, 11.8},
    {0.0220, 0.040, 0.207, 0.255, 0.951, 1.03, 2.86, 4.14, 7.14, 11.8},
    {0.0105, 0.050, 0.171, 0.204, 0.954, 1.03, 2.86, 4.13, 7.14, 11.8},
    {0.0612, 0.079, 0.137, 0.154, 0.956, 1.02, 2.86, 4.12, 7.14, 11.8},
    {0.0297, 0.030, 0.030, 0.030, 0.956, 1.02, 2.86, 4.12, 7.14, 11.8}};

struct Setup {
  sim::Scenario s = sim::LoadScenario(std::string(SCOLE_SOURCE_DIR) + "/data/configs/scole-roll180.yaml");
  model::Spacecraft sc = model::Spacecraft::Build(s.model, {false, 0.0});
  dynamics::InertiaIntegrals ii = dynamics::ComputeInertiaIntegrals(sc, true);
  Vec3 B = s.model.FindPoint("B")->x, e = Vec3::UnitX();
  maneuver::BangBang plan{e.dot(sc.Mass().InertiaAbout(B) * e), std::numbers::pi, 60.0, 10.0};
};

using Table = std::vector<dynamics::ModalEigenvalues>;

Table Frozen(const Setup& r, const dynamics::SingleAxisLinear& sa) {
  Table out;
  for (double t : kTimes) {
    const maneuver::AxisState a = r.plan.At(t);
    dynamics::ReferenceMotion m;
    m.w = a.rate * r.e;
    m.dw = a.accel * r.e;
    m.V = -m.w.cross(r.B);
    m.dV = -m.dw.cross(r.B);
    Mat G, K;
    sa.Matrices(m, G, K);
    out.push_back(dynamics::FrozenEigenvalues(sa.M(), G, K, 12));
  }
  return out;
}

double Seconds(const std::function<void()>& f, int repeat) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeat; ++i) f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeat;
}

}  // namespace

int main() {
  const Setup r;
  using dynamics::Stiffening;
  Table qconv, qcons, fconv, fcons;
  // Timing: building the equations (modes, polarisation) and the 12 eigen-solutions.
  const double tq = Seconds([&] {
    const dynamics::QuasiModal qm(r.ii, Stiffening::kConventional, 20);
    const dynamics::SingleAxisLinear sa(qm, r.e, -r.e.cross(r.B));
    qconv = Frozen(r, sa);
  }, 5);
  const dynamics::QuasiModal qm(r.ii, Stiffening::kConventional, 20);
  const dynamics::SingleAxisLinear saq(qm, r.e, -r.e.cross(r.B));
  const double tq_eig = Seconds([&] { qconv = Frozen(r, saq); }, 20);
  const dynamics::QuasiModal qm2(r.ii, Stiffening::kConsistent, 20);
  qcons = Frozen(r, dynamics::SingleAxisLinear(qm2, r.e, -r.e.cross(r.B)));
  const dynamics::FirstOrderFree full(r.ii, Stiffening::kConventional), full2(r.ii, Stiffening::kConsistent);
  double tf_build = 0;
  const double tf = Seconds([&] {
    const auto t0 = std::chrono::steady_clock::now();
    const dynamics::SingleAxisLinear sa(full, r.e, -r.e.cross(r.B));
    tf_build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fconv = Frozen(r, sa);
  }, 1);
  fcons = Frozen(r, dynamics::SingleAxisLinear(full2, r.e, -r.e.cross(r.B)));

  std::printf("## Timing (one run each; this machine)\n\n");
  std::printf("| equations | DOFs | build + 12 eigen-solutions | 12 eigen-solutions |\n|---|---|---|---|\n");
  std::printf("| quasi-modal, n = 20 | 20 | %.1f ms | %.2f ms |\n", 1e3 * tq, 1e3 * tq_eig);
  std::printf("| full FE order | %d | %.2f s | %.2f s |\n\n", full.dof(), tf, tf - tf_build);

  std::printf("## Table 6: frequencies [Hz], modes 3-12 (modes 1-2: 0 in both)\n\n");
  std::printf("Each cell: paper / quasi-modal conventional / quasi-modal consistent / full order conventional.\n\n");
  std::printf("| t [s] |");
  for (int k = 3; k <= 12; ++k) std::printf(" mode %d |", k);
  std::printf("\n|---|");
  for (int k = 3; k <= 12; ++k) std::printf("---|");
  std::printf("\n");
  for (int i = 0; i < 12; ++i) {
    std::printf("| %.2f |", kTimes[i]);
    for (int k = 2; k < 12; ++k)
      std::printf(" %.4g / %.4f / %.4f / %.4f |", kPaperF[i][k - 2], qconv[i].frequencies_hz[k],
                  qcons[i].frequencies_hz[k], fconv[i].frequencies_hz[k]);
    std::printf("\n");
  }
  std::printf("\n## Table 5: real parts [1/s], modes 7-12 (first flexible pair first)\n\n");
  std::printf("Each cell: quasi-modal conventional / quasi-modal consistent / full order conventional / full consistent.\n\n");
  std::printf("| t [s] |");
  for (int k = 7; k <= 12; ++k) std::printf(" mode %d |", k);
  std::printf("\n|---|");
  for (int k = 7; k <= 12; ++k) std::printf("---|");
  std::printf("\n");
  for (int i = 0; i < 12; ++i) {
    std::printf("| %.2f |", kTimes[i]);
    for (int k = 6; k < 12; ++k)
      std::printf(" %.3e / %.3e / %.3e / %.3e |", qconv[i].real_parts[k], qcons[i].real_parts[k], fconv[i].real_parts[k],
                  fcons[i].real_parts[k]);
    std::printf("\n");
  }
  return 0;
}
