// Style adaptation (Eq. 7): dw/dt = sum_i K_w,i (w_i - w), with scalar or diagonal gains,
// each a constant, schedule, expression or event-switched value.
#include "engine/network/kinds.h"

namespace sp::network {
namespace {

class StyleBlock : public Block {
 public:
  StyleBlock(const spec::Style& s, int dim, std::vector<double> initial)
      : spec_(s), initial_(std::move(initial)) {
    name = s.name;
    span = s.span;
    size = dim;
    state_signals.push_back({s.name + ".w", 0, dim});
  }

  void connect(Linker& link) override {
    for (const auto& in : spec_.inputs) {
      Term t;
      t.source = link.vector(in.signal, size, in.span);
      if (in.gain.size() != 1 && int(in.gain.size()) != size) {
        link.ctx().error(in.span, "style '" + name + "': input '" + in.signal + "' has " +
                                      std::to_string(in.gain.size()) + " gains; expected 1 (scalar) or " +
                                      std::to_string(size) + " (diagonal)");
        continue;
      }
      for (const auto& g : in.gain) t.gains.push_back(link.param(g, "gain of style input '" + in.signal + "'"));
      terms_.push_back(std::move(t));
    }
    w_out_ = declare(link, *this, "w", size, false);
  }
  void initial(double* y) const override { std::copy(initial_.begin(), initial_.end(), y + offset); }
  int rhs(const RhsEnv& e, double* ydot, std::string*) const override {
    const double* w = e.y + offset;
    double* d = ydot + offset;
    for (int j = 0; j < size; ++j) d[j] = 0.0;
    for (const Term& t : terms_) {
      if (t.gains.size() == 1) {
        const double k = t.gains[0].value(e);
        for (int j = 0; j < size; ++j) d[j] += k * (t.source.value(e, j) - w[j]);
      } else {
        for (int j = 0; j < size; ++j) d[j] += t.gains[j].value(e) * (t.source.value(e, j) - w[j]);
      }
    }
    return 0;
  }
  bool has_jacobian() const override { return true; }
  void jacobian(const RhsEnv& e, const JacobianSink& J) const override {
    for (const Term& t : terms_)
      for (int j = 0; j < size; ++j) {
        double k = t.gains[t.gains.size() == 1 ? 0 : j].value(e);
        J.add(offset + j, offset + j, -k);
        if (t.source.state >= 0) J.add(offset + j, t.source.state + j, k);   // vectors are states or held
      }
  }
  void publish(const RhsEnv& e, double* signals, double*) const override {
    if (w_out_.valid()) std::copy(e.y + offset, e.y + offset + size, signals + w_out_.offset);
  }

 private:
  struct Term { Source source; std::vector<Param> gains; };
  spec::Style spec_;
  std::vector<double> initial_;
  std::vector<Term> terms_;
  engine::SignalSlot w_out_;
};

}  // namespace

std::unique_ptr<Block> make_style_block(const spec::Style& s, int dim, std::vector<double> initial) {
  return std::make_unique<StyleBlock>(s, dim, std::move(initial));
}

}  // namespace sp::network
