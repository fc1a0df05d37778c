// The paper's ground model (Sec. 4.1, Eqs. 16-18) at every contact point below the ground
// plane: vertical spring-damper and viscous horizontal friction. The spring is explicit;
// the dampers are linearly implicit per contact link (a 6x6 solve with that link's
// rigid-body inertia, halved for margin), because 2500 N s/m per corner on a 1 kg foot
// diverges explicitly at 0.5 ms (docs/physics.md).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "engine/world/body_kinematics.h"

namespace sp::world {

/// Contact forces of one body for the current state, world frame.
struct BodyContact {
  std::vector<btVector3> point_pos;     ///< world position per BodyModel::points entry (contact points only)
  std::vector<btVector3> point_force;   ///< per BodyModel::points entry (zero if not in contact)
  std::vector<char> in_contact;         ///< per BodyModel::points entry
  std::vector<btVector3> link_force;    ///< per BodyModel::contact_links entry
  std::vector<btVector3> link_torque;   ///< about the link COM, per contact_links entry
};

/// The implicit dampers' matrix: C += J^T diag(d) J for one contact point at r from the
/// link's COM (J = [I, -skew(r)] maps the link's (v, omega) to the point's velocity),
/// bit for bit what the 6x6 product gives, at a fraction of its cost.
void add_damping_term(const Eigen::Vector3d& d, const Eigen::Vector3d& r, Eigen::Matrix<double, 6, 6>& C);

/// Computes the contact forces of body `b` at its current kinematics for a step of dt; a body
/// with ground_contact = false gets its points' positions and no force.
void compute_ground_contact(const BodyModel& b, const BodyKinematics& kin, const spec::Ground& g, double dt,
                            BodyContact& out);

}  // namespace sp::world
