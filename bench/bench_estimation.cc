// Cost of one style-phase EM update (D = 22 channels, J = 6 styles; goal: a few microseconds
// on the fast path) against a baseline measured in the same process: one evaluation of the
// model's bases with derivatives on the table path (the least any EKF update must do).
// The white model-error update (the paper's) and the AR(1) one (EmConfig::error_time) are
// timed beside the defaults.
// The model is learned from synthetic sequences of an analytic 22-channel model.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "controllers/estimation/cop_phase_observer.h"
#include "controllers/estimation/style_phase_em.h"
#include "controllers/pattern/learn.h"
#include "tests/estimation/fourier_model.h"

namespace {

using Clock = std::chrono::steady_clock;

// Median over `reps` runs of the time per call of f(i), i = 0..n-1 [s].
template <class F>
double per_call(F&& f, int n, int reps = 9) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    auto a = Clock::now();
    for (int i = 0; i < n; ++i) f(i);
    t.push_back(std::chrono::duration<double>(Clock::now() - a).count() / n);
  }
  std::nth_element(t.begin(), t.begin() + reps / 2, t.end());
  return t[reps / 2];
}

sp::pattern::LearnedModel learned_model(int D, int J) {
  sp::estimation::testing::FourierModel truth(D, J);
  std::vector<sp::pattern::Sequence> data;
  Eigen::MatrixXd F(D, J);
  for (int s = 0; s < 10; ++s) {
    sp::pattern::Sequence q;
    q.source = "synthetic" + std::to_string(s);
    for (int d = 0; d < D; ++d) q.columns.push_back("ch" + std::to_string(d));
    q.dt = 0.01;
    Eigen::VectorXd w = truth.mean_style();
    for (int j = 1; j < J; ++j) w(j) = 0.3 * std::sin(1.7 * s + j);
    double period = 0.8 + 0.03 * s;
    int L = static_cast<int>(4 * period / q.dt);
    q.y.resize(L, D);
    for (int i = 0; i < L; ++i) {
      truth.bases(2 * M_PI * i * q.dt / period, F, nullptr);
      q.y.row(i) = (F * w).transpose();
    }
    data.push_back(q);
  }
  sp::pattern::LearnOptions opt;
  opt.styles = J;
  opt.restarts = 0;
  std::string err;
  auto m = sp::pattern::learn(data, opt, nullptr, &err);
  if (!m) {
    std::fprintf(stderr, "bench_estimation: learning failed: %s\n", err.c_str());
    std::exit(1);
  }
  return *m;
}

}  // namespace

int main() {
  const int D = 22, J = 6, n = 20000;
  sp::pattern::LearnedModel table = learned_model(D, J);
  sp::pattern::LearnedModel exact = table.with_evaluation(sp::pattern::Evaluation::Exact);
  std::vector<Eigen::VectorXd> ys;
  Eigen::MatrixXd F(D, J), dF(D, J);
  for (int i = 0; i < 1000; ++i) {
    table.bases(0.05 * i, F, nullptr);
    ys.push_back(F * table.mean_style());
  }
  double sink = 0;
  double base = per_call([&](int i) { table.bases(0.05 * i, F, &dF); sink += F(0, 0); }, n);
  auto em_cost = [&](const sp::pattern::LearnedModel& m, bool acquire, int calls, double error_time = -1) {
    sp::estimation::EmConfig cfg;
    cfg.acquire = acquire;
    if (error_time >= 0) cfg.error_time = error_time;
    sp::estimation::StylePhaseEm em(m, cfg);
    std::vector<double> s(em.state_size());
    em.init(s);
    sp::estimation::EmWorkspace ws;
    return per_call([&](int i) { em.update(s, ys[i % ys.size()], 0.01, ws); }, calls);
  };
  double em_fast = em_cost(table, false, n);
  double em_white = em_cost(table, false, n, 0.0);
  double em_ar1 = em_cost(table, false, n, 0.08);
  double em_acq = em_cost(table, true, n);
  double em_exact = em_cost(exact, false, n / 20);
  sp::estimation::CopPhaseObserver cop({});
  std::vector<double> cs(sp::estimation::CopPhaseObserver::state_size());
  cop.init(cs);
  double cop_cost = per_call([&](int i) { cop.update(cs, 0.05 * std::sin(0.003 * i), 0.0005); }, n * 10);
  std::printf("baseline: bases + derivatives, table path (D = %d, J = %d): %8.3f us\n", D, J, base * 1e6);
  std::printf("EM update, fast path (table), no acquisition:      %8.3f us  (%.2f x baseline)\n", em_fast * 1e6,
              em_fast / base);
  std::printf("  the same, white model error (the paper):         %8.3f us  (%.2f x baseline)\n", em_white * 1e6,
              em_white / base);
  std::printf("  the same, AR(1) model error (0.08 s):            %8.3f us  (%.2f x baseline)\n", em_ar1 * 1e6,
              em_ar1 / base);
  std::printf("EM update, fast path, with phase acquisition:      %8.3f us  (%.2f x baseline)\n", em_acq * 1e6,
              em_acq / base);
  std::printf("EM update, exact GP path, no acquisition:          %8.3f us  (%.2f x baseline)\n", em_exact * 1e6,
              em_exact / base);
  std::printf("CoP phase observer update:                         %8.3f us  (%.2f x baseline)\n", cop_cost * 1e6,
              cop_cost / base);
  return sink == 12345.678 ? 1 : 0;
}
