#include <cmath>

#include "engine/network/kinds.h"

namespace sp::network {

std::unique_ptr<Block> make_builtin_block(const spec::Oscillator& osc, engine::BuildContext& ctx) {
  if (osc.kind == "phase") return make_phase_block(osc, ctx);
  if (osc.kind == "hopf") return make_hopf_block(osc, ctx);
  if (osc.kind == "afo") return make_afo_block(osc, ctx);
  if (osc.kind == "matsuoka") return make_matsuoka_block(osc, ctx);
  if (osc.kind == "kuramoto") return make_kuramoto_block(osc, ctx);
  return nullptr;
}

engine::SignalSlot declare(Linker& link, const Block& b, const std::string& output, int size, bool phase) {
  return link.ctx().output(b.name, output, size, phase, b.span);
}

double unwrap_next(double previous, double wrapped) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  return wrapped + two_pi * std::round((previous - wrapped) / two_pi);
}

}  // namespace sp::network
