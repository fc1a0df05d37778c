// The compiled, immutable physics layout of a scene: bodies as Bullet will build them,
// contact points, couplings, actuators and the signal slots they publish or read.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dsl/spec/scene.h"
#include "engine/sensors/body_signals.h"
#include "engine/world/world.h"

namespace sp::world {

using Vec3 = std::array<double, 3>;

/// One link as Bullet sees it: a centre-of-mass frame along the principal axes of the link's
/// inertia. Those axes are the spec link frame's own (rotated = false, the usual case, every
/// scene-language link) or, for a full inertia tensor, turned by `axes` from them.
struct LinkModel {
  std::string name;
  int parent = -1;              ///< spec link index of the parent; -1 for the base
  Vec3 origin{};                ///< joint position in the parent's link frame [m]
  Vec3 com{};                   ///< centre of mass in this link's frame [m]
  Vec3 inertia{};               ///< principal moments about the COM, Bullet link axes [kg m^2]
  /// true: the principal axes (Bullet's link frame) are turned from the spec link axes by
  /// `axes` (x, y, z, w; a vector in Bullet link axes -> spec link axes). false: the same axes.
  bool rotated = false;
  std::array<double, 4> axes{0, 0, 0, 1};
  double mass = 0.0;
  spec::Joint joint;            ///< copy of the spec joint (ignored for the base)
  spec::Shape shape;
  Vec3 shape_offset{};
  std::vector<spec::Link::MoreShape> more_shapes;   ///< further contact shapes (spec::Link)
};

/// A 1-DOF joint (revolute or prismatic): what PD servos and torque inputs act on.
struct JointModel {
  std::string name;             ///< signal name ("r_knee")
  int link = 0;                 ///< spec link index (>= 1); Bullet link index is link - 1
  int dof = 0;                  ///< index into the body's joint velocities (Bullet dof order)
  int cfg = 0;                  ///< index into the body's joint positions (Bullet order)
  double effort_limit = 0.0;    ///< 0 = unlimited
  double damping = 0.0;         ///< viscous joint damping [N m s/rad]
  double initial = 0.0;
  spec::Span span;
  bool limited = false;         ///< `limits`: a one-sided spring-damper outside [lower, upper]
  double lower = 0.0, upper = 0.0;
};

/// A named point fixed on a link.
struct PointModel {
  std::string name;
  int link = 0;                 ///< spec link index
  Vec3 r_com{};                 ///< position relative to the link's COM, Bullet link axes [m]
  bool contact = false;
};

/// Contact points one link may carry (the implicit damper solve keeps them on the stack).
inline constexpr int kMaxContactPointsPerLink = 16;

/// The points of one link that touch the ground (a foot), solved together.
struct ContactLink {
  int link = 0;                 ///< spec link index
  std::vector<int> points;      ///< indices into BodyModel::points
};

struct BodyModel {
  std::string name;
  spec::Span span;
  bool fixed_base = false;
  bool ground_contact = true;         ///< false: no ground force on its contact points
  std::vector<LinkModel> links;       ///< spec order; links[0] is the base
  std::vector<JointModel> joints;     ///< 1-DOF joints in spec order
  std::vector<PointModel> points;
  std::vector<ContactLink> contact_links;
  int n_contact_points = 0;
  int n_pos_vars = 0;                 ///< Bullet joint position variables (4 per spherical)
  int n_dofs = 0;                     ///< Bullet joint velocity dofs
  std::array<double, 3> base_pos{};   ///< initial base link frame position [m]
  std::array<double, 4> base_quat{0, 0, 0, 1};
  Vec3 base_lin_vel{};
  double total_mass = 0.0;
  int state_offset = 0;               ///< start of this body's block in the world state
  sensors::BodySignals signals;

  /// Doubles in the state: base (pos 3, quat 4, omega 3, vel 3), q, qdot, PD inertia cache.
  int state_size() const { return 13 + n_pos_vars + 2 * n_dofs; }
};

/// Spring-damper between points on two bodies (paper Eq. 19).
struct CouplingModel {
  std::string name;
  int body_a = 0, link_a = 0, body_b = 0, link_b = 0;   ///< body index, spec link index
  Vec3 r_a{}, r_b{};            ///< points relative to the links' COMs [m]
  std::array<double, 9> kp{}, kd{};   ///< row-major [N/m], [N s/m]
  engine::SignalSlot force;     ///< force on b [N], world frame
  bool stable = false;          ///< linearly implicit damping (docs/physics.md, Couplings)
  /// stable: the state holds the pair's point inverse inertia W = W_a + W_b (9 doubles,
  /// row-major, world frame) here, refreshed with the PD cache; -1 otherwise.
  int cache_offset = -1;
};

/// A group of joints under one PD servo (paper Eq. 15) with stabilised damping.
struct PdGroup {
  std::string name;
  int body = 0;
  std::vector<int> joints;      ///< indices into BodyModel::joints
  double kp = 0.0, kd = 0.0;    ///< [N m/rad], [N m s/rad]
  double effort_limit = 0.0;    ///< 0 = unlimited
  engine::InputId target = -1;  ///< -1: hold the joints' initial positions
  std::vector<double> hold;     ///< targets when there is no target signal
};

/// Joint torques read from a signal and added directly.
struct TorqueGroup {
  std::string name;
  int body = 0;
  std::vector<int> joints;
  engine::InputId torque = -1;
};

class WorldModel {
 public:
  Vec3 gravity{0, 0, -9.81};
  double step = 0.5e-3;         ///< the experiment's step [s]: the implicit dampers assume it
  bool rk4 = false;             ///< Bullet's RK4 instead of semi-implicit Euler
  double max_joint_speed = 100.0;   ///< Bullet's speed cap (world { max_joint_speed })
  spec::Ground ground;
  std::vector<BodyModel> bodies;
  std::vector<CouplingModel> couplings;
  std::vector<PdGroup> pd;
  std::vector<TorqueGroup> torques;
  int state_size = 0;
  /// Declared signals that no reader uses (publish_only_read): not published, NaN.
  std::vector<engine::SignalSlot> unpublished;

  /// Body index by name; -1 if absent.
  int find_body(const std::string& name) const {
    for (size_t i = 0; i < bodies.size(); ++i)
      if (bodies[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

/// Bullet settings that stylephase sets explicitly (docs/physics.md explains each).
struct BulletSettings {
  static constexpr double link_damping = 0.0;          ///< Bullet default 0.04 (+ quadratic)
  static constexpr double max_coordinate_velocity = 100.0;  ///< Bullet's default, set explicitly
                                                            ///< (world { max_joint_speed } changes it)
  static constexpr bool can_sleep = false;             ///< deactivation off
  static constexpr bool gyro_term = true;
  static constexpr int inertia_refresh_steps = 40;     ///< PD inverse-inertia cache refresh
};

/// Divergence thresholds (docs/physics.md).
struct DivergenceLimits {
  static constexpr double pinned_fraction = 0.99;      ///< of max_coordinate_velocity
  static constexpr double max_link_speed = 50.0;       ///< [m/s]
  static constexpr double max_penetration = 0.2;       ///< contact point below the ground [m]
};

}  // namespace sp::world
