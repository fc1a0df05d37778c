// Cost per 0.5 ms co-simulation step of the oscillator network through SUNDIALS, against a
// hand-written RK4 of the same equations measured in the same process (the baseline).
// Cases: the paper's network (pg: a phase oscillator with 2 held inputs + a 6-dimensional
// style with 1 held input; with 3 internal phases: Fig. 4 + style) and one phase oscillator
// with N = 10, 100, 1000 held inputs. Inputs change every step, as in a run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "engine/network/network.h"
#include "engine/network/standalone_context.h"

namespace {

using namespace sp;
using Method = spec::Integrator::Method;
constexpr double kDt = 0.5e-3;
constexpr int kStyle = 6;

spec::Expr num(double v) { return spec::Expr::constant(v); }
spec::Value value(double v) { spec::Value x; x.expr = num(v); return x; }

spec::Oscillator phase(const std::string& name, double omega, std::vector<std::string> inputs, double k) {
  spec::Oscillator o;
  o.name = name;
  o.kind = "phase";
  o.params["omega"] = value(omega);
  for (auto& s : inputs) o.inputs.push_back({s, num(k), num(0.0), {}});
  return o;
}

// The scenes: "paper" (pg + style, external inputs), "fig4" (3 internal phases + style),
// "inputs<N>" (one oscillator with N external inputs).
spec::Scene scene(const std::string& which, int n, Method method) {
  spec::Scene s;
  s.network.integrator.method = method;
  s.network.integrator.rtol = 1e-8;
  s.network.integrator.atol = 1e-10;
  spec::Style st;
  st.name = "pg_style";
  st.dim = kStyle;
  st.inputs.push_back({"ext.style", {num(100.0)}, {}});
  if (which == "paper") {
    s.network.oscillators.push_back(phase("pg", 4.2, {"ext.p0", "ext.p1"}, 35.0));
    s.network.styles.push_back(st);
  } else if (which == "fig4" || which == "fig4_only") {
    s.network.oscillators.push_back(phase("p1", 4.2, {"p2.phase", "p3.phase"}, 30.0));
    s.network.oscillators.push_back(phase("p2", 3.9, {"p1.phase"}, 30.0));
    s.network.oscillators.push_back(phase("p3", 4.6, {"p1.phase"}, 40.0));
    if (which == "fig4") s.network.styles.push_back(st);
  } else {
    std::vector<std::string> in;
    for (int i = 0; i < n; ++i) in.push_back("ext.p" + std::to_string(i));
    s.network.oscillators.push_back(phase("pg", 4.2, in, 30.0 / n));
  }
  return s;
}

void network_step(benchmark::State& state, std::string which, int n, Method method) {
  spec::Scene s = scene(which, n, method);
  network::StandaloneContext ctx(s);
  for (int i = 0; i < std::max(n, 2); ++i) ctx.table.add("ext.p" + std::to_string(i), 1, true);
  ctx.table.add("ext.style", kStyle);
  auto model = network::compile_network(s, ctx);
  auto inputs = ctx.resolve();
  if (!ctx.errors.empty()) {
    state.SkipWithError(ctx.errors[0].c_str());
    return;
  }
  network::NetworkSim sim(*model);
  std::vector<double> signals(ctx.table.total_size(), 0.0);
  const int style_at = ctx.table.find("ext.style")->offset;
  double t = 0.0;
  for (auto _ : state) {
    for (int i = 0; i < std::max(n, 2); ++i) signals[i] = 4.0 * t + 0.01 * i;   // ext.p* come first
    for (int j = 0; j < kStyle; ++j) signals[style_at + j] = std::sin(t + j);
    auto st = sim.advance(t, kDt, signals, inputs);
    if (!st.ok) {
      state.SkipWithError(st.message.c_str());
      return;
    }
    t += kDt;
  }
  state.counters["rhs_per_step"] = double(sim.rhs_evaluations()) / double(state.iterations());
}

// The baseline: the paper's network as plain C++ with a hand-written RK4.
void hand_rk4(benchmark::State& state) {
  double y[1 + kStyle] = {0}, k[4][1 + kStyle], tmp[1 + kStyle], in[2], w_in[kStyle];
  auto f = [&](const double* x, double* d) {
    d[0] = 4.2 + 35.0 * std::sin(in[0] - x[0]) + 35.0 * std::sin(in[1] - x[0]);
    for (int j = 0; j < kStyle; ++j) d[1 + j] = 100.0 * (w_in[j] - x[1 + j]);
  };
  double t = 0.0;
  const int n = 1 + kStyle;
  for (auto _ : state) {
    in[0] = 4.0 * t;
    in[1] = 4.0 * t + 0.01;
    for (int j = 0; j < kStyle; ++j) w_in[j] = std::sin(t + j);
    f(y, k[0]);
    for (int i = 0; i < n; ++i) tmp[i] = y[i] + 0.5 * kDt * k[0][i];
    f(tmp, k[1]);
    for (int i = 0; i < n; ++i) tmp[i] = y[i] + 0.5 * kDt * k[1][i];
    f(tmp, k[2]);
    for (int i = 0; i < n; ++i) tmp[i] = y[i] + kDt * k[2][i];
    f(tmp, k[3]);
    for (int i = 0; i < n; ++i) y[i] += kDt / 6.0 * (k[0][i] + 2 * (k[1][i] + k[2][i]) + k[3][i]);
    benchmark::DoNotOptimize(y);
    t += kDt;
  }
}

// Collects real time per iteration to print ratios against the baseline.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) ns[r.benchmark_name()] = r.GetAdjustedCPUTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("baseline/hand_rk4_paper", hand_rk4);
  struct M { const char* name; Method m; };
  for (M m : {M{"arkode_erk_default", Method::ArkodeErk}, M{"rk4_no_sundials", Method::Rk4},
              M{"cvode_adams", Method::CvodeAdams}, M{"cvode_bdf", Method::CvodeBdf}}) {
    benchmark::RegisterBenchmark((std::string("paper/") + m.name).c_str(), network_step, "paper", 0, m.m);
    benchmark::RegisterBenchmark((std::string("fig4+style/") + m.name).c_str(), network_step, "fig4", 0, m.m);
  }
  // No external inputs: no restart per step (what the restart after input jumps costs).
  benchmark::RegisterBenchmark("fig4_internal_only/arkode_erk_default", network_step, "fig4_only", 0, Method::ArkodeErk);
  for (int n : {10, 100, 1000})
    benchmark::RegisterBenchmark(("inputs/" + std::to_string(n) + "/arkode_erk_default").c_str(), network_step,
                                 "inputs", n, Method::ArkodeErk);
  benchmark::Initialize(&argc, argv);
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  auto base = rep.ns.find("baseline/hand_rk4_paper");
  if (base == rep.ns.end()) return 0;
  std::printf("\nper 0.5 ms step, CPU time (the machine is shared), ratio to the hand-written RK4 baseline (%.3f us):\n", base->second / 1e3);
  for (const auto& [name, t] : rep.ns) std::printf("  %-36s %9.3f us  x%.1f\n", name.c_str(), t / 1e3, t / base->second);
  for (int n : {10, 100, 1000}) {
    auto it = rep.ns.find("inputs/" + std::to_string(n) + "/arkode_erk_default");
    if (it != rep.ns.end()) std::printf("  N = %4d inputs: %.4f us per input\n", n, it->second / 1e3 / n);
  }
  return 0;
}
