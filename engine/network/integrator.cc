#include "engine/network/integrator.h"

namespace sp::network {

std::unique_ptr<Integrator> make_integrator(const spec::Integrator& config, const OdeProblem& p,
                                            std::string* error) {
  using M = spec::Integrator::Method;
  switch (config.method) {
    case M::CvodeAdams:
    case M::CvodeBdf: return make_cvode(config, p, error);
    case M::ArkodeErk:
    case M::ArkodeDirk:
    case M::ArkodeImex: return make_arkode(config, p, error);
    case M::Rk4: return make_rk4(config, p, error);
  }
  *error = "unknown integration method";
  return nullptr;
}

}  // namespace sp::network
