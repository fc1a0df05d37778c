// Bodies (trees of links), ground contact and couplings, as the checked scene gives them.
#pragma once

#include "dsl/spec/common.h"

namespace sp::spec {

/// Collision / inertia shape of a link, centred at Link::shape_offset in the link frame.
/// Capsules and cylinders are along the shape's z axis; the shape's axes are the link
/// frame's unless `quat` turns them (a URDF's turned collision box or cylinder).
struct Shape {
  enum class Kind { None, Box, Capsule, Sphere, Cylinder };
  Kind kind = Kind::None;
  Vec3 size{0, 0, 0};    ///< Box: full edge lengths (x, y, z)
  double radius = 0.0;   ///< Sphere, Capsule, Cylinder
  double length = 0.0;   ///< Capsule (between the cap centres), Cylinder
  std::array<double, 4> quat{0, 0, 0, 1};   ///< shape axes -> link axes (x, y, z, w)
  bool turned() const { return quat[0] != 0 || quat[1] != 0 || quat[2] != 0 || quat[3] != 1; }
  Span span;
};

struct Joint {
  enum class Type { Fixed, Revolute, Prismatic, Spherical };
  Type type = Type::Fixed;
  std::string name;      ///< joint name for signals ("r_knee"); empty: the link's name
  Vec3 axis{0, 0, 1};    ///< unit vector in the (parent-parallel) link frame
  bool limited = false;
  double lower = 0.0;    ///< [rad] or [m]
  double upper = 0.0;
  double armature = 0.0; ///< rotor inertia added to the joint [kg m^2] or [kg]
  double damping = 0.0;  ///< viscous joint damping [N m s/rad] or [N s/m]
  double effort_limit = 0.0;  ///< max |torque| or |force|; 0 = unlimited
  double initial = 0.0;  ///< initial position [rad] or [m] (1-DOF joints)
  Span span;
};

/// A named point fixed on a link, for the spring-damper ground model and couplings.
struct Point {
  std::string name;
  Vec3 pos{0, 0, 0};     ///< in the link frame [m]
  bool contact = false;  ///< true: a ground-contact point of the paper's model
  Span span;
};

/// One link of a body. Link frames are parallel to the world frame in the zero pose
/// (z up, x forward); a link's frame origin is its joint, at `origin` in the parent frame.
struct Link {
  std::string name;
  int parent = -1;        ///< index into Body::links; -1 for the base (links[0])
  Vec3 origin{0, 0, 0};   ///< joint position in the parent link frame [m]
  Joint joint;            ///< ignored for the base
  Shape shape;
  Vec3 shape_offset{0, 0, 0};
  /// Further contact shapes with their offsets in the link frame (a URDF link with several
  /// collision elements); the scene's `shape` replaces them all.
  struct MoreShape {
    Shape shape;
    Vec3 offset{0, 0, 0};
  };
  std::vector<MoreShape> more_shapes;
  double mass = 0.0;      ///< [kg] > 0
  Vec3 com{0, 0, 0};      ///< centre of mass in the link frame [m]
  Mat3 inertia{};         ///< about the COM, link-frame axes [kg m^2]; filled from the shape when not given
  bool inertia_given = false;
  std::vector<Point> points;
  Span span;
};

struct Body {
  std::string name;
  bool fixed_base = false;
  /// false: the ground applies no force to this body's contact points (they stay points of
  /// its CoP and support signals, which then see no load), e.g. a user standing in an
  /// exoskeleton's shoes. Spring-damper ground only.
  bool ground_contact = true;
  Vec3 base_pos{0, 0, 0};           ///< initial base-frame position [m]
  std::array<double, 4> base_quat{0, 0, 0, 1};  ///< x, y, z, w
  Vec3 base_lin_vel{0, 0, 0};
  std::vector<Link> links;          ///< links[0] is the base
  Span span;

  int find_link(const std::string& n) const {
    for (size_t i = 0; i < links.size(); ++i)
      if (links[i].name == n) return static_cast<int>(i);
    return -1;
  }
};

/// Ground contact, chosen per scene.
struct Ground {
  enum class Model { None, SpringDamper, Bullet };
  Model model = Model::None;
  double height = 0.0;    ///< plane z [m]
  // SpringDamper (paper Eqs. 16-18), applied at every contact point below the plane:
  double kp_z = 0.0;      ///< [N/m]
  double kd_z = 0.0;      ///< [N s/m]
  double kd_x = 0.0;      ///< [N s/m]
  double kd_y = 0.0;      ///< [N s/m]
  // Bullet's own collision:
  double friction = 0.8;
  double restitution = 0.0;
  Span span;
};

/// A spring-damper between a point on one body and a point on another (paper Eq. 19).
/// Force on b: kp (p_a - p_b) + kd (v_a - v_b); on a the opposite.
struct Coupling {
  std::string name;
  std::string body_a, link_a;  Vec3 point_a{0, 0, 0};
  std::string body_b, link_b;  Vec3 point_b{0, 0, 0};
  Mat3 kp{};   ///< [N/m]
  Mat3 kd{};   ///< [N s/m]
  /// `damper = stable`: the damping is linearly implicit in the two points' articulated
  /// inverse inertia (docs/physics.md, Couplings); false: explicit, as Eq. 19 is written.
  bool stable = false;
  Span span;
};

}  // namespace sp::spec
