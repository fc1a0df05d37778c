// spec::Network -> NetworkModel: one block per oscillator and style adapter, laid out in one
// state vector; inputs that name another block's state are read from the state vector
// (exact coupling inside the network), and so are outputs computed from a block's states;
// all others are held over each co-simulation step.
#include <charconv>
#include <map>

#include "engine/network/block.h"
#include "engine/plugin/oscillator_plugin.h"

namespace sp::network {
namespace {

std::string where(const spec::Span& s) {
  if (!s.valid()) return "";
  return " (" + s.file + ":" + std::to_string(s.line) + ":" + std::to_string(s.col) + ")";
}

// Splits "name[i]" into ("name", i); i = -1 without an index.
std::pair<std::string, int> split_index(const std::string& s) {
  if (s.empty() || s.back() != ']') return {s, -1};
  auto lb = s.rfind('[');
  if (lb == std::string::npos) return {s, -1};
  int i = -1;
  auto [p, ec] = std::from_chars(s.data() + lb + 1, s.data() + s.size() - 1, i);
  if (ec != std::errc() || p != s.data() + s.size() - 1) return {s, -1};
  return {s.substr(0, lb), i};
}

class NetworkLinker : public Linker {
 public:
  NetworkLinker(NetworkModel& m, engine::BuildContext& ctx) : m_(m), ctx_(ctx) {
    for (const auto& b : m.blocks_) {
      for (const auto& s : b->state_signals) state_[s.name] = {b->offset + s.element, s.size};
      for (const auto& c : b->computed_signals) computed_[c.name] = {b.get(), c.index};
    }
  }

  Source scalar(const std::string& signal, const spec::Span& span) override {
    auto [base, index] = split_index(signal);
    if (auto it = state_.find(base); it != state_.end()) {
      auto [first, n] = it->second;
      if (index < 0 && n == 1) return Source{first, -1};
      if (index >= 0 && index < n) return Source{first + index, -1};
      ctx_.error(span, index < 0 ? "signal '" + signal + "' has " + std::to_string(n) +
                                       " elements; an oscillator input takes one (e.g. " + base + "[0])"
                                 : "index " + std::to_string(index) + " is out of range for '" + base +
                                       "' (" + std::to_string(n) + " elements)");
      return Source{first, -1};
    }
    if (auto it = computed_.find(signal); it != computed_.end()) return Source{-1, -1, it->second.first, it->second.second};
    return Source{-1, held(signal, 1, span)};
  }

  Source vector(const std::string& signal, int size, const spec::Span& span) override {
    if (auto it = state_.find(signal); it != state_.end()) {
      if (it->second.second != size)
        ctx_.error(span, "signal '" + signal + "' has " + std::to_string(it->second.second) +
                             " elements, expected " + std::to_string(size) + " (the style dimension)");
      return Source{it->second.first, -1};
    }
    return Source{-1, held(signal, size, span)};
  }

  Param param(const spec::Expr& e, const std::string& what,
              const std::function<std::optional<int>(const std::string&)>& locals) override {
    expr::Names names;
    names.signal = [this](const std::string& n, const spec::Span& s) -> std::optional<engine::InputId> {
      return ctx_.input(n, 1, s);
    };
    names.local = locals;
    Param p;
    p.expr = expr::compile(e, names, [&](const spec::Span& s, const std::string& msg) {
      ctx_.error(s.valid() ? s : e.span, what + ": " + msg);
    });
    p.is_const = p.expr.is_constant();
    m_.reads_signals_ = m_.reads_signals_ || p.expr.uses_signals();
    p.constant = p.is_const ? p.expr.constant_value() : 0.0;
    p.held = !locals && p.expr.is_discontinuous();
    if (p.expr.latch_count() > 0) {
      p.latch_offset = m_.latch_size_;
      m_.latch_size_ += p.expr.latch_count();
      m_.latch_exprs_.emplace_back(p.expr, p.latch_offset);
    }
    return p;
  }

  engine::BuildContext& ctx() override { return ctx_; }

 private:
  NetworkModel& m_;
  engine::BuildContext& ctx_;
  std::map<std::string, std::pair<int, int>> state_;   // name -> (first element, size)
  std::map<std::string, int> held_;                    // external signal -> held offset
  std::map<std::string, std::pair<const Block*, int>> computed_;   // output computed from states -> (block, index)

  int held(const std::string& signal, int size, const spec::Span& span) {
    if (auto it = held_.find(signal); it != held_.end()) return it->second;
    engine::InputId id = ctx_.input(signal, size, span);
    int off = m_.held_size_;
    m_.held_size_ += size;
    m_.externals_.push_back({id, off, size});
    held_[signal] = off;
    return off;
  }
};

std::unique_ptr<Block> make_block(const spec::Network& net, const spec::Oscillator& osc,
                                  engine::BuildContext& ctx) {
  if (auto b = make_builtin_block(osc, ctx)) return b;
  for (const auto& t : net.types)
    if (t.name == osc.kind) return make_custom_block(osc, t, ctx);
  if (auto b = make_plugin_block(osc, ctx)) return b;
  std::string known = "phase, hopf, afo, matsuoka, kuramoto";
  for (const auto& t : net.types) known += ", " + t.name;
  for (const auto& k : plugin::oscillator_plugins().kinds()) known += ", " + k;
  ctx.error(osc.span, "oscillator '" + osc.name + "': unknown kind '" + osc.kind + "' (known: " + known + ")");
  return nullptr;
}

}  // namespace

NetworkModel::~NetworkModel() = default;

std::string describe(const Block& b) { return "oscillator '" + b.name + "'" + where(b.span); }

std::unique_ptr<const NetworkModel> compile_network(const spec::Scene& scene, engine::BuildContext& ctx,
                                                    const NetworkOptions& options) {
  auto m = std::make_unique<NetworkModel>();
  const spec::Network& net = scene.network;
  m->integrator_ = net.integrator;
  for (const auto& osc : net.oscillators) {
    auto b = make_block(net, osc, ctx);
    if (!b) continue;
    b->name = osc.name;
    b->span = osc.span;
    m->blocks_.push_back(std::move(b));
  }
  for (const auto& s : net.styles) {
    int dim = s.dim;
    if (!s.model.empty()) {
      int model_dim = options.style_dim ? options.style_dim(s.model) : 0;
      if (model_dim <= 0) {
        ctx.error(s.span, "style '" + s.name + "': cannot get the style dimension of model '" + s.model + "'");
        continue;
      }
      if (dim > 0 && dim != model_dim) {
        ctx.error(s.span, "style '" + s.name + "' has dimension " + std::to_string(dim) + " but model '" +
                              s.model + "' has " + std::to_string(model_dim) + " styles");
        continue;
      }
      dim = model_dim;
    }
    if (dim <= 0) {
      ctx.error(s.span, "style '" + s.name + "' needs a model (model = <pattern model>) or a dimension");
      continue;
    }
    std::vector<double> initial = s.initial;
    if (!initial.empty() && int(initial.size()) != dim) {
      ctx.error(s.span, "style '" + s.name + "': initial has " + std::to_string(initial.size()) +
                            " elements, expected " + std::to_string(dim));
      initial.clear();
    }
    if (initial.empty() && !s.model.empty() && options.style_mean) initial = options.style_mean(s.model);
    if (int(initial.size()) != dim) initial.assign(dim, 0.0);
    m->blocks_.push_back(make_style_block(s, dim, std::move(initial)));
  }
  int offset = 0;
  for (auto& b : m->blocks_) {
    b->offset = offset;
    offset += b->size;
  }
  m->ode_size_ = offset;
  NetworkLinker link(*m, ctx);
  for (auto& b : m->blocks_) b->connect(link);
  int unwrap = 0;
  for (auto& b : m->blocks_) {
    b->unwrap_offset = unwrap;
    unwrap += 2 * b->unwrap_count();
    m->has_jacobian_ = m->has_jacobian_ && b->has_jacobian();
    m->has_stiff_ = m->has_stiff_ || b->stiff();
  }
  m->unwrap_size_ = unwrap;
  return m;
}

}  // namespace sp::network
