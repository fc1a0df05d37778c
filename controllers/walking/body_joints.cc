#include "controllers/walking/body_joints.h"

namespace sp::walking {

bool body_joints(controllers::NodeParams& p, const std::string& key, BodyJoints* out) {
  const std::string name = p.required_text(key);
  if (name.empty()) return false;
  const spec::Body* b = p.ctx().scene().find_body(name);
  if (!b) {
    p.error(key, "no body named '" + name + "'");
    return false;
  }
  *out = BodyJoints{};
  for (size_t i = 1; i < b->links.size(); ++i) {
    const spec::Joint& j = b->links[i].joint;
    if (j.type != spec::Joint::Type::Revolute && j.type != spec::Joint::Type::Prismatic) continue;
    out->names.push_back(j.name.empty() ? b->links[i].name : j.name);
    out->initial.push_back(j.initial);
  }
  if (out->names.empty()) {
    p.error(key, "body '" + name + "' has no revolute or prismatic joints");
    return false;
  }
  return true;
}

}  // namespace sp::walking
