// The 1-DOF joints of the body a walking node's parameter names.
#pragma once

#include <string>
#include <vector>

#include "controllers/common/node_params.h"

namespace sp::walking {

/// Names and initial positions of a body's 1-DOF joints, in the order of its joint
/// signals (spec link order; a joint without a name takes its link's name).
struct BodyJoints {
  std::vector<std::string> names;
  std::vector<double> initial;
};

/// The joints of body `name`; false (and an error at the parameter) when there is no such body.
bool body_joints(controllers::NodeParams& p, const std::string& key, BodyJoints* out);

}  // namespace sp::walking
