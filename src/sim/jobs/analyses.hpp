#pragma once
// Analyses beside the integration (private to src/sim/jobs), each a named function of the
// plan and the model returning data: the summary formats them, nothing here writes.
#include <vector>

#include "plan.hpp"
#include "record.hpp"
#include "scole/core/table.hpp"

namespace scole::sim::jobs {

/// Free space, full order: M, G, K_S, K_NS and F* of Eq. 50 at each export time,
/// x = [R_1 | beta | q] (body frame, the model's units).
std::vector<MatrixSet> FreeSpaceMatrices(const Plan& plan, const Built& built);

/// Fig. 7: the distributed scheme's nodal forces per unit angular acceleration of a
/// free-space rotation (m(p) w' x r about the pivot), one per mesh node, then the body's force
/// and moment at O.
struct ForceDistribution {
  std::vector<Vec3> nodal;  ///< per mesh node [force / (rad/s^2)]
  Vec3 body_force = Vec3::Zero(), body_moment = Vec3::Zero();
};
ForceDistribution DistributedForces(const Plan& plan, const Built& built);
/// force-distribution.csv: the appendage nodes' positions and forces, and the body's row.
Table ForceDistributionTable(const Plan& plan, const Built& built, const ForceDistribution& forces);

/// Eq. 57: the three components of the zero-order moment about the rotation point at `times`
/// (a rotation about a non-principal axis needs moments about the other two axes too).
std::vector<Vec3> ZeroOrderMoments(const Plan& plan, const Built& built, const std::vector<double>& times);

}  // namespace scole::sim::jobs
