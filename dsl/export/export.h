// Checked scene -> URDF and MJCF (`stylephase export`, docs/urdf.md). Every number is written
// with the fewest digits (15 to 17) that read back as the same double.
#pragma once

#include <optional>
#include <string>

#include "dsl/spec/scene.h"

namespace sp::dsl {

/// One body as URDF; nullopt with `error` when URDF cannot hold it (a spherical joint, an
/// armature). Points (URDF has no element for them) follow as the scene block that adds them.
/// `source` names the scene in the file's header comment.
std::optional<std::string> body_to_urdf(const spec::Body& b, const std::string& source, std::string* error);

/// Every body of the scene as one MJCF model: gravity and the experiment's step, a free joint
/// for a floating base, explicit inertials, each link's shape as a geom (colliding only with
/// the ground plane, written when the scene has a ground), each point as a site. Names are
/// `body.link`, `body.joint`, `body.point`.
std::optional<std::string> scene_to_mjcf(const spec::Scene& s, const std::string& source, std::string* error);

}  // namespace sp::dsl
