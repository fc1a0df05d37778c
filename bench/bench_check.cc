// How long `check` takes on a generated 10,000-line scene (goal: under 1 s), against a
// baseline measured in the same process: tokenizing the same text (the least any check
// must do). Prints the absolute times and the ratio.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "dsl/lex/lexer.h"
#include "dsl/load.h"

namespace {

// A scene of exactly `lines` lines: bodies with links and joints, couplings, parameters,
// custom oscillators with inputs, and a long record list.
std::string generate_scene(int lines) {
  std::vector<std::string> out;
  out.push_back("oscillator_type lin(k = 1) {");
  out.push_back("  state x = 0");
  out.push_back("  input u");
  out.push_back("  d x / dt = -k * x + u");
  out.push_back("  output phase = atan2(x, 1)");
  out.push_back("}");
  int bodies = 180;
  for (int b = 0; b < bodies; ++b) {
    out.push_back("body b" + std::to_string(b) + " {");
    out.push_back("  position = [0, " + std::to_string(b) + ", 1] m");
    out.push_back("  link l0 { shape = box(0.2 m, 0.2 m, 0.1 m); mass = 5 kg }");
    for (int l = 1; l < 10; ++l) {
      out.push_back("  link l" + std::to_string(l) + " {");
      out.push_back("    parent = l" + std::to_string(l - 1) + "; origin = [0, 0, -0.3] m");
      out.push_back("    joint = revolute { axis = [0, 1, 0]; limits = [-90 deg, 90 deg]; damping = 0.1 N*m*s/rad }");
      out.push_back("    shape = capsule(radius = 0.03 m, length = 0.25 m); mass = 1.5 kg");
      out.push_back("  }");
    }
    out.push_back("}");
  }
  for (int c = 0; c + 1 < bodies; ++c)
    out.push_back("coupling c" + std::to_string(c) + " { a = b" + std::to_string(c) + ".l9 @ [0, 0, -0.1] m; b = b" +
                  std::to_string(c + 1) + ".l9; kp = 150 N/m; kd = 5 N*s/m }");
  for (int o = 0; o < 400; ++o)
    out.push_back("oscillator o" + std::to_string(o) + " = lin { k = " + std::to_string(1 + o % 7) +
                  "; u = b" + std::to_string(o % bodies) + ".l" + std::to_string(o % 10) + ".angle }");
  out.push_back("experiment e {");
  out.push_back("  duration = 10 s");
  out.push_back("  record = [");
  int fixed_tail = 2;
  int p = 0;
  while (static_cast<int>(out.size()) < lines - fixed_tail - 300) {
    out.push_back("    b" + std::to_string(p % bodies) + ".l" + std::to_string(p % 10) + ".angle,");
    ++p;
  }
  out.push_back("    o0.phase]");
  out.push_back("}");
  int k = 0;
  while (static_cast<int>(out.size()) < lines)
    out.push_back("param p" + std::to_string(k++) + " = " + std::to_string(k) + " * 0.5 m + 2 cm");
  std::string text;
  for (const auto& l : out) text += l + "\n";
  return text;
}

template <class F>
double median_seconds(int reps, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) {
    auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main() {
  const int lines = 10000;
  std::string text = generate_scene(lines);
  size_t nl = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  sp::dsl::LoadResult first = sp::dsl::load_scene_text(text, "bench.sps");
  if (!first.ok()) {
    std::fprintf(stderr, "generated scene does not check:\n%s", first.rendered().c_str());
    return 1;
  }
  double check = median_seconds(5, [&] {
    auto r = sp::dsl::load_scene_text(text, "bench.sps");
    if (!r.ok()) std::abort();
  });
  double lex = median_seconds(5, [&] {
    sp::dsl::Diagnostics d;
    auto t = sp::dsl::lex(text, "bench.sps", d);
    if (t.tokens.empty()) std::abort();
  });
  std::printf("scene: %zu lines, %zu bytes, %zu bodies, %zu oscillators\n", nl, text.size(),
              first.scene->bodies.size(), first.scene->network.oscillators.size());
  std::printf("check (parse + check to spec::Scene): %.1f ms (median of 5)\n", check * 1e3);
  std::printf("baseline (tokenize only):             %.1f ms (median of 5)\n", lex * 1e3);
  std::printf("ratio check / tokenize: %.1f\n", check / lex);
  std::printf("goal: check under 1 s -> %s\n", check < 1.0 ? "met" : "NOT met");
  return 0;
}
