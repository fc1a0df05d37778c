// BodyModel -> btMultiBody with every Bullet default that matters set explicitly, and the
// conversion between a multibody's state and its block of the flat run state.
#pragma once

#include <memory>
#include <span>

#include "engine/world/bullet.h"
#include "engine/world/world_model.h"

namespace sp::world {

/// Builds the multibody of `b` in its zero pose (link frames parallel to the world's);
/// rk4: Bullet's RK4 integration instead of its semi-implicit Euler; max_speed: Bullet's cap
/// on joint and base speeds (world { max_joint_speed }).
std::unique_ptr<btMultiBody> make_multibody(const BodyModel& b, bool rk4,
                                            double max_speed = BulletSettings::max_coordinate_velocity);

/// Writes the state block (layout: BodyModel::state_size) into the multibody; the trailing
/// PD inertia cache is not Bullet's and is left to the caller.
void write_multibody_state(const BodyModel& b, std::span<const double> block, btMultiBody& mb);
/// Reads the multibody's pose and velocities into the state block (not the cache part).
void read_multibody_state(const BodyModel& b, const btMultiBody& mb, std::span<double> block);
/// The block of the scene's initial pose and velocity (cache part zero).
void initial_body_state(const BodyModel& b, std::span<double> block);

/// Offset of the PD inverse-inertia cache (n_dofs doubles) inside a body's block.
inline int inertia_cache_offset(const BodyModel& b) { return 13 + b.n_pos_vars + b.n_dofs; }

}  // namespace sp::world
