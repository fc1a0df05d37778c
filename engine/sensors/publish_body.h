// Writes one body's sensor signals (docs/physics.md: names, frames, units) from its
// kinematics and contact forces. Joint torques are written by the actuators in step().
#pragma once

#include <span>
#include <vector>

#include "engine/world/body_kinematics.h"
#include "engine/sensors/support_polygon.h"
#include "engine/world/ground_contact.h"

namespace sp::sensors {

/// Work arrays of publish_body, kept between calls (no allocation per step).
struct PublishScratch {
  std::vector<Point2> touching, hull;
};

/// Publishes joints, base, COM, links and (if `contact` is not null) contact, CoP and
/// support-polygon signals of body b into `signals`.
void publish_body(const world::BodyModel& b, const btMultiBody& mb, const world::BodyKinematics& kin,
                  const world::BodyContact* contact, const spec::Ground& ground, std::span<double> signals,
                  PublishScratch& scratch);

}  // namespace sp::sensors
