#include "engine/network/coupling.h"

#include <cmath>

namespace sp::network {

void PhaseCoupling::connect(const std::vector<spec::OscInput>& inputs, Linker& link) {
  terms_.clear();
  for (const auto& in : inputs) {
    Term t;
    t.source = link.scalar(in.signal, in.span);
    t.gain = link.param(in.gain, "gain of input '" + in.signal + "'");
    t.offset = link.param(in.offset, "offset of input '" + in.signal + "'");
    all_const_ = all_const_ && t.gain.is_const && t.offset.is_const;
    terms_.push_back(std::move(t));
  }
}

double PhaseCoupling::sum(const RhsEnv& e, double phi) const {
  double s = 0.0;
  if (all_const_) {
    for (const Term& t : terms_) s += t.gain.constant * std::sin(t.source.value(e) - phi - t.offset.constant);
    return s;
  }
  for (const Term& t : terms_) s += t.gain.value(e) * std::sin(t.source.value(e) - phi - t.offset.value(e));
  return s;
}

void PhaseCoupling::jacobian(const RhsEnv& e, double phi, int row, int self, double scale,
                             const JacobianSink& J) const {
  for (const Term& t : terms_) {
    double d = scale * t.gain.value(e) * std::cos(t.source.value(e) - phi - t.offset.value(e));
    J.add(row, self, -d);
    t.source.add_jacobian(e, row, d, J);
  }
}

}  // namespace sp::network
