#include "engine/run/checkpoint.h"

#include <bit>
#include <cstring>

#include "engine/io/atomic_file.h"

namespace sp::run {
namespace {

constexpr const char* kMagic = "stylephase-checkpoint/1";
static_assert(std::endian::native == std::endian::little, "checkpoints are written little-endian");

void put(std::string& out, const std::vector<double>& v) {
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}

}  // namespace

bool write_checkpoint(const std::string& path, const Checkpoint& c, std::string* error) {
  nlohmann::ordered_json h = c.header;
  h["step"] = c.state.step;
  h["t"] = c.state.t;
  nlohmann::json ml = nlohmann::json::array(), sl = nlohmann::json::array();
  for (const auto& l : c.progress.metric_latches) ml.push_back(l.size());
  for (const auto& l : c.progress.stop_latches) sl.push_back(l.size());
  h["sizes"] = {{"world", c.state.world.size()},       {"network", c.state.network.size()},
                {"nodes", c.state.nodes.size()},       {"signals", c.state.signals.size()},
                {"accumulators", c.progress.accumulators.size()}, {"metric_latches", ml},
                {"stop_latches", sl}};
  std::string out = std::string(kMagic) + "\n" + h.dump() + "\n";
  for (const auto* v : {&c.state.world, &c.state.network, &c.state.nodes, &c.state.signals, &c.progress.accumulators})
    put(out, *v);
  for (const auto& l : c.progress.metric_latches) put(out, l);
  for (const auto& l : c.progress.stop_latches) put(out, l);
  return io::write_file_atomic(path, out, error);
}

bool read_checkpoint(const std::string& path, Checkpoint* c, std::string* error) {
  std::string text;
  if (!io::read_file(path, &text, error)) return false;
  auto bad = [&](const std::string& why) {
    *error = path + ": " + why;
    return false;
  };
  const size_t l1 = text.find('\n');
  if (l1 == std::string::npos || text.compare(0, l1, kMagic) != 0) return bad("not a stylephase checkpoint");
  const size_t l2 = text.find('\n', l1 + 1);
  if (l2 == std::string::npos) return bad("cut short");
  try {
    c->header = nlohmann::ordered_json::parse(text.substr(l1 + 1, l2 - l1 - 1));
    const auto& s = c->header.at("sizes");
    size_t at = l2 + 1;
    auto take = [&](std::vector<double>& v, size_t n) {
      if (text.size() < at + n * sizeof(double)) return false;
      v.resize(n);
      std::memcpy(v.data(), text.data() + at, n * sizeof(double));
      at += n * sizeof(double);
      return true;
    };
    bool ok = take(c->state.world, s.at("world")) && take(c->state.network, s.at("network")) &&
              take(c->state.nodes, s.at("nodes")) && take(c->state.signals, s.at("signals")) &&
              take(c->progress.accumulators, s.at("accumulators"));
    c->progress.metric_latches.clear();
    c->progress.stop_latches.clear();
    for (size_t n : s.at("metric_latches")) ok = ok && take(c->progress.metric_latches.emplace_back(), n);
    for (size_t n : s.at("stop_latches")) ok = ok && take(c->progress.stop_latches.emplace_back(), n);
    if (!ok || at != text.size()) return bad("cut short or of another size than its header says");
    c->state.step = c->header.at("step");
    c->state.t = c->header.at("t");
  } catch (const std::exception& e) {
    return bad(std::string("unreadable header: ") + e.what());
  }
  return true;
}

}  // namespace sp::run
