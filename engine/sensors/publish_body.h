// Writes one body's sensor signals (docs/physics.md: names, frames, units) from its
// kinematics and contact forces. Joint torques are written by the actuators in step().
#pragma once

#include <span>

#include "engine/world/body_kinematics.h"
#include "engine/world/ground_contact.h"

namespace sp::sensors {

/// Publishes joints, base, COM, links and (if `contact` is not null) contact, CoP and
/// support-polygon signals of body b into `signals`.
void publish_body(const world::BodyModel& b, const btMultiBody& mb, const world::BodyKinematics& kin,
                  const world::BodyContact* contact, const spec::Ground& ground, std::span<double> signals);

}  // namespace sp::sensors
