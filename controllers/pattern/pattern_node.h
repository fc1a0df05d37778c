// The pattern-generator node (kind `pattern`, paper Eq. 2): y = g(phi, w) = sum_j w_j f_j(phi)
// from its phase and style inputs every control step; ydot = dF/dphi w * dphi/dt when a
// `rate` input is given, else 0.
#pragma once

#include <memory>

#include "controllers/common/node_params.h"
#include "engine/plugin/node.h"

namespace sp::pattern {

/// Builds a `pattern` node: reads `model` (a pattern_model node's name), `phase`, `style` and
/// the optional `rate` and `exact` parameters, loads the model file (shared per scene) and
/// declares the outputs y and ydot (size D). Scene errors go to ctx at the parameter's span.
std::unique_ptr<engine::Node> make_pattern_node(const spec::Node& n, engine::BuildContext& ctx);

/// Loads the model of the pattern_model node called `model_node` (resolving its file against
/// the scene); null after reporting an error at `span`.
std::shared_ptr<const class LearnedModel> model_of_scene_node(const std::string& model_node,
                                                             const spec::Span& span,
                                                             engine::BuildContext& ctx);

/// The model of the pattern_model node named by the required parameter `key` of the node `p`
/// reads, errors at the parameter's span; null (and `p` failed) after an error.
std::shared_ptr<const class LearnedModel> model_param(controllers::NodeParams& p, const std::string& key);

}  // namespace sp::pattern
