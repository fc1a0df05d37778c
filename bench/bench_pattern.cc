// Learning time (S = 60 sequences, D = 13 channels, C = 150 phases) and the cost of y and
// dy/dphi by the exact GP path and the fast table. Prints ratios against baselines measured
// in this process: the table against the exact path, and learning against its own SVD step.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>

#include "controllers/pattern/alignment.h"
#include "controllers/pattern/learn.h"
#include "controllers/pattern/style_svd.h"

namespace {

using namespace sp::pattern;

// 60 synthetic running-like sequences: D = 13 channels, periods 150-190 samples, 6 cycles,
// a few style directions and 0.5 % noise; the shortest period (150) sets C = 150.
const std::vector<Sequence>& demonstrations() {
  static std::vector<Sequence> data = [] {
    std::vector<Sequence> out;
    std::mt19937_64 rng(1);
    std::normal_distribution<double> noise(0.0, 0.005);
    for (int s = 0; s < 60; ++s) {
      Sequence q;
      q.source = "synthetic" + std::to_string(s);
      q.dt = 1.0 / 150;
      const double T = 150.0 + 40.0 * s / 59.0;
      const int L = static_cast<int>(6.2 * T);
      q.y.resize(L, 13);
      for (int d = 0; d < 13; ++d) q.columns.push_back("j" + std::to_string(d));
      const double a = std::sin(0.37 * s), b = std::cos(0.21 * s), c = 0.01 * s;
      for (int i = 0; i < L; ++i) {
        double p = 2 * std::numbers::pi * i / T;
        for (int d = 0; d < 13; ++d)
          q.y(i, d) = 0.4 * std::sin(p + 0.5 * d) + 0.1 * a * std::sin(2 * p + d) +
                      0.05 * b * std::cos(3 * p - d) + c * std::cos(p) + 0.05 * d + noise(rng);
      }
      out.push_back(std::move(q));
    }
    return out;
  }();
  return data;
}

LearnOptions options() {
  LearnOptions o;
  o.styles = 6;  // as in the paper
  return o;
}

const LearnedModel& model() {
  static LearnedModel m = [] {
    std::string err;
    auto r = learn(demonstrations(), options(), nullptr, &err);
    if (!r) {
      std::fprintf(stderr, "bench_pattern: %s\n", err.c_str());
      std::abort();
    }
    return *r;
  }();
  return m;
}

void BM_Learn(benchmark::State& st) {
  for (auto _ : st) {
    std::string err;
    auto m = learn(demonstrations(), options(), nullptr, &err);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_Learn)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_AlignAndSvd(benchmark::State& st) {
  for (auto _ : st) {
    AlignedData a;
    std::string err;
    align(demonstrations(), 0, false, &a, &err);
    StyleFactorization f = factorize(a.cycles, 0.98, 6);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_AlignAndSvd)->Unit(benchmark::kMillisecond)->Iterations(3);

template <bool kExact, bool kDeriv>
void BM_Eval(benchmark::State& st) {
  const LearnedModel& m = model();
  Eigen::MatrixXd F(m.channels(), m.styles()), dF(m.channels(), m.styles());
  const Eigen::VectorXd w = m.mean_style();
  Eigen::VectorXd y(m.channels()), dy(m.channels());
  double phi = 0.1;
  for (auto _ : st) {
    if constexpr (kExact) m.bases_exact(phi, F, kDeriv ? &dF : nullptr);
    else m.bases_table(phi, F, kDeriv ? &dF : nullptr);
    y.noalias() = F * w;
    if constexpr (kDeriv) dy.noalias() = dF * w;
    benchmark::DoNotOptimize(y.data());
    benchmark::DoNotOptimize(dy.data());
    phi += 0.0123;  // a new phase each call, as in a run
  }
}
BENCHMARK_TEMPLATE(BM_Eval, true, false)->Name("BM_ExactY");
BENCHMARK_TEMPLATE(BM_Eval, true, true)->Name("BM_ExactYdY");
BENCHMARK_TEMPLATE(BM_Eval, false, false)->Name("BM_TableY");
BENCHMARK_TEMPLATE(BM_Eval, false, true)->Name("BM_TableYdY");

// Records each benchmark's CPU time per iteration (ns; robust on a loaded machine) for the ratios printed at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) ns[r.benchmark_name()] = r.GetAdjustedCPUTime() *
        (r.time_unit == benchmark::kMillisecond ? 1e6 : r.time_unit == benchmark::kMicrosecond ? 1e3 : 1.0);
  }
  std::map<std::string, double> ns;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const LearnedModel& m = model();
  std::printf("model: S = 60, D = %d, J = %d, C = %d, table %d points\n", m.channels(), m.styles(),
              m.info().samples, m.table_points());
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  auto get = [&](const char* prefix) {
    for (const auto& [k, v] : rep.ns)
      if (k.rfind(prefix, 0) == 0) return v;
    return std::nan("");
  };
  std::printf("\nratios (same process):\n");
  std::printf("  learn / (align + SVD)        %8.1f   (GP hyperparameter fits dominate)\n",
              get("BM_Learn") / get("BM_AlignAndSvd"));
  std::printf("  exact / table, y             %8.1f\n", get("BM_ExactY") / get("BM_TableY"));
  std::printf("  exact / table, y and dy/dphi %8.1f\n", get("BM_ExactYdY") / get("BM_TableYdY"));
  benchmark::Shutdown();
  return 0;
}
