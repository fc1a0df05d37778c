// The phase coupling of Eq. 6: sum_i K_i sin(phi_i - phi - psi_i) over any number of inputs,
// shared by every kind that has a phase (phase, hopf, afo, custom types with a phase).
#pragma once

#include <vector>

#include "engine/network/block.h"

namespace sp::network {

class PhaseCoupling {
 public:
  /// Resolves the inputs' sources, gains and offsets.
  void connect(const std::vector<spec::OscInput>& inputs, Linker& link);
  /// sum_i K_i sin(phi_i - phi - psi_i) at phase `phi`.
  double sum(const RhsEnv& e, double phi) const;
  /// Adds the Jacobian of `scale` * sum with respect to phi (at state index `row`/`self`)
  /// and to internal input phases into row `row`.
  void jacobian(const RhsEnv& e, double phi, int row, int self, double scale,
                const JacobianSink& J) const;
  int size() const { return static_cast<int>(terms_.size()); }

 private:
  struct Term { Source source; Param gain; Param offset; };
  std::vector<Term> terms_;
  bool all_const_ = true;
};

}  // namespace sp::network
