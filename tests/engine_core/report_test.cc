#include "engine/io/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include "engine/io/atomic_file.h"
#include "engine/io/report_assets.h"
#include "engine/io/report_info.h"

namespace sp::io {
namespace {

// A build without engine/io/report/node_modules cannot write pages: a skip on a developer's
// machine, a failure in CI (CI=true), where tools/setup.sh installs the libraries.
#define REQUIRE_LIBRARIES()                                                                     \
  do {                                                                                          \
    if (assets::kHaveLibraries) break;                                                          \
    const char* ci = std::getenv("CI");                                                         \
    if (ci && std::string(ci) == "true") FAIL() << "built without engine/io/report/node_modules"; \
    GTEST_SKIP() << "built without engine/io/report/node_modules (run tools/setup.sh)";         \
  } while (0)

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test process and test: ctest -j runs the cases as parallel processes.
    dir_ = (fs::temp_directory_path() / ("sp_report_test_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::remove_all(dir_);
    std::string err;
    ASSERT_TRUE(make_dirs(dir_, &err)) << err;
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    std::string err;
    ASSERT_TRUE(make_dirs(fs::path(dir_ + "/" + name).parent_path().string(), &err)) << err;
    ASSERT_TRUE(write_file_atomic(dir_ + "/" + name, text, &err)) << err;
  }
  std::string dir_;
};

// The page's DATA object (between "const DATA = " and ";</script>").
json page_data(const std::string& html) {
  const std::string key = "const DATA = ";
  size_t a = html.find(key);
  size_t b = html.find(";</script>", a);
  if (a == std::string::npos || b == std::string::npos) return json();
  return json::parse(html.substr(a + key.size(), b - a - key.size()), nullptr, false);
}

std::string unbase64(const std::string& s) {
  std::string out;
  int val = 0, bits = -8;
  for (char c : s) {
    const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* p = std::strchr(k, c);
    if (c == '=' || !p) break;
    val = (val << 6) | int(p - k);
    bits += 6;
    if (bits >= 0) {
      out += char((val >> bits) & 0xff);
      bits -= 8;
    }
  }
  return out;
}

// The page's inflated data buffer (DATA.blob: base64 of zlib-deflated bytes).
std::string unbase85(const std::string& s) {
  const std::string k = "!#()*+,-./0123456789:;=?@ABCDEFGHIJKLMNOPQRSTUVWXYZ[]^_abcdefghijklmnopqrstuvwxyz{|}~";
  std::string out;
  for (size_t i = 0; i < s.size(); i += 5) {
    const size_t digits = std::min<size_t>(5, s.size() - i);
    uint64_t v = 0;
    for (size_t j = 0; j < 5; ++j) v = v * 85 + (j < digits ? k.find(s[i + j]) : 84);
    for (size_t j = 0; j + 1 < digits; ++j) out += char((v >> (24 - 8 * j)) & 0xff);
  }
  return out;
}

std::string inflated(const json& d) {
  const std::string z = unbase85(d["blob"].get<std::string>());
  EXPECT_EQ(z.size(), d["blob_len"].get<size_t>());
  std::string out(d["blob_bytes"].get<size_t>(), '\0');
  uLongf len = out.size();
  if (uncompress(reinterpret_cast<Bytef*>(out.data()), &len, reinterpret_cast<const Bytef*>(z.data()), z.size()) != Z_OK)
    return {};
  out.resize(len);
  return out;
}

// One column {off, n, w} of the buffer: byte planes joined, float64 deltas summed, float32
// and int16 zigzag residuals added to the prediction 2 w[i-1] - w[i-2] (as common.js does).
template <typename T>
std::vector<T> decode(const std::string& buf, const json& c) {
  const size_t off = c["off"], n = c["n"], w = c["w"];
  EXPECT_EQ(w, sizeof(T));
  const uint64_t mask = w == 8 ? ~uint64_t(0) : (uint64_t(1) << (8 * w)) - 1;
  std::vector<T> v(n);
  uint64_t p1 = 0, p2 = 0;
  for (size_t i = 0; i < n; ++i) {
    uint64_t d = 0;
    for (size_t b = 0; b < w; ++b) d |= uint64_t(uint8_t(buf[off + b * n + i])) << (8 * b);
    uint64_t x;
    if (w == 8) {
      x = p1 + d;
    } else {
      const uint64_t r = (d >> 1) ^ (~(d & 1) + 1);   // zigzag back to a residual (modulo 2^64)
      x = (r + 2 * p1 - p2) & mask;
    }
    p2 = p1;
    p1 = x;
    std::memcpy(&v[i], &x, sizeof(T));   // little-endian
  }
  return v;
}

// The three.js source in the page (empty when the page has no replay).
std::string three_src(const std::string& html) {
  const std::string key = "<script id=\"three-src\" type=\"text/plain\">";
  size_t a = html.find(key), b = html.find("</script>", a);
  return a == std::string::npos ? std::string() : html.substr(a + key.size(), b - a - key.size());
}

const char* kManifest = R"({"outcome":"fell","outcome_text":"fell at 0.5 s </script>","stopped_at":0.5,"complete":false,
  "experiment":{"name":"e","duration":2},
  "bodies":[{"name":"robot","links":[{"name":"pelvis","parent":null},{"name":"l_foot","parent":"pelvis"}]}]})";

TEST_F(ReportTest, StoresChartsAsFloat32AndLinkPositionsOnlyForTheReplay) {
  REQUIRE_LIBRARIES();
  write("signals.csv",
        "t,pg.phase,robot.pelvis.pos[0],robot.pelvis.pos[1],robot.pelvis.pos[2],robot.base.height\n"
        "0,0.1,0,0,0.8,0.8\n0.25,1.2,0.1,0,0.8,0.79\n0.5,nan,3.5,-1,0.7,0.4\n");
  write("manifest.json", kManifest);
  write("metrics.json", R"({"E":0.25,"late":null})");
  std::string html, err;
  ASSERT_TRUE(make_html_report(dir_, &html, &err)) << err;
  json d = page_data(html);
  ASSERT_TRUE(d.is_object()) << "no parsable DATA in the page";
  EXPECT_EQ(d["rows"], 3);
  const std::string buf = inflated(d);
  ASSERT_EQ(buf.size(), d["blob_bytes"].get<size_t>()) << "the data inflates";
  EXPECT_EQ(decode<double>(buf, d["t"]), (std::vector<double>{0, 0.25, 0.5}));
  auto phase = decode<float>(buf, d["series"]["pg.phase"]);
  ASSERT_EQ(phase.size(), 3u);
  EXPECT_FLOAT_EQ(phase[1], 1.2f);
  EXPECT_TRUE(std::isnan(phase[2])) << "a value that was not finite stays missing (a gap), not a number";
  EXPECT_TRUE(d["series"].contains("robot.base.height"));
  EXPECT_FALSE(d["series"].contains("robot.pelvis.pos[0]")) << "link positions feed the replay, not charts";
  // int16 quantised over the column's range: exact to range / 65534
  const json& q = d["replay"]["cols"]["robot.pelvis.pos[0]"];
  auto raw = decode<int16_t>(buf, q);
  ASSERT_EQ(raw.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    double v = q["lo"].get<double>() + (raw[i] + 32767) * q["scale"].get<double>();
    EXPECT_NEAR(v, (std::vector<double>{0, 0.1, 3.5})[i], 3.5 / 65534);
  }
  EXPECT_TRUE(d["metrics"]["late"].is_null()) << "a metric without a value stays null for the page";
  EXPECT_EQ(d["report"]["units"]["pg.phase"], "rad");
  EXPECT_EQ(d["report"]["units"]["robot.base.height"], "m");
  EXPECT_EQ(html.find("fell at 0.5 s </script>"), std::string::npos) << "\"</\" inside the data must be escaped";
  EXPECT_EQ(html.find("__DATA__"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos) << "the report must be self-contained";
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("uPlot"), std::string::npos);
  EXPECT_GT(three_src(html).size(), 100000u) << "three.js is embedded (deflated) when link positions are recorded";
  EXPECT_EQ(d["state"]["truncated"], false);
}

TEST_F(ReportTest, NoThreeJsWithoutLinkPositionsAndTheReplayResampled) {
  REQUIRE_LIBRARIES();
  write("manifest.json", kManifest);
  write("signals.csv", "t,pg.phase\n0,0\n0.5,1\n");
  std::string html, err;
  ASSERT_TRUE(make_html_report(dir_, &html, &err)) << err;
  EXPECT_EQ(three_src(html), "") << "nothing to replay: no three.js";
  EXPECT_TRUE(page_data(html)["replay"].is_null());
  // 1 ms rows for 1 s: the replay holds 25 frames a second (and the last row), interpolated
  std::string csv = "t,robot.pelvis.pos[0],robot.pelvis.pos[1],robot.pelvis.pos[2]\n";
  for (int r = 0; r <= 1000; ++r) csv += std::to_string(r * 0.001) + "," + std::to_string(r * 0.001) + ",0,0.8\n";
  write("signals.csv", csv);
  ASSERT_TRUE(make_html_report(dir_, &html, &err)) << err;
  json d = page_data(html);
  const std::string buf = inflated(d);
  EXPECT_EQ(d["replay"]["rows"], 26);
  auto ft = decode<double>(buf, d["replay"]["t"]);
  ASSERT_EQ(ft.size(), 26u);
  EXPECT_NEAR(ft[1], 1.0 / 25, 1e-12);
  const json& q = d["replay"]["cols"]["robot.pelvis.pos[0]"];
  auto raw = decode<int16_t>(buf, q);
  EXPECT_NEAR(q["lo"].get<double>() + (raw[1] + 32767) * q["scale"].get<double>(), 1.0 / 25, 1e-4)
      << "x = t, interpolated at the frame's time";
  EXPECT_GT(three_src(html).size(), 100000u);
}

TEST_F(ReportTest, TruncatedSignalsAndAMissingManifestAreSaid) {
  REQUIRE_LIBRARIES();
  // the manifest says 5 rows were recorded, the file holds 3 (cut at a row boundary)
  write("manifest.json", R"({"outcome":"completed","complete":true,"recorded_rows":5,"experiment":{"name":"e","duration":2}})");
  write("signals.csv", "t,a\n0,1\n0.5,2\n1,3\n");
  std::string html, err;
  ASSERT_TRUE(make_html_report(dir_, &html, &err)) << err;
  json d = page_data(html);
  EXPECT_EQ(d["state"]["truncated"], true);
  EXPECT_EQ(d["state"]["recorded_rows"], 5);
  EXPECT_NE(d["notes"].dump().find("3 of the 5 rows"), std::string::npos) << d["notes"].dump();
  // cut inside a row: the partial row is dropped, the page says so
  write("signals.csv", "t,a\n0,1\n0.5,2\n1,");
  ASSERT_TRUE(make_html_report(dir_, &html, &err)) << err;
  d = page_data(html);
  EXPECT_EQ(d["rows"], 2);
  EXPECT_EQ(d["state"]["cut_row"], true);
  EXPECT_EQ(d["state"]["truncated"], true);
  // a malformed row in the middle is still an error
  write("signals.csv", "t,a\n0,1\n0.5\n1,3\n");
  EXPECT_FALSE(make_html_report(dir_, &html, &err));
  // no manifest: a partial page (signals with default figures), saying so
  std::filesystem::remove(dir_ + "/manifest.json");
  write("signals.csv", "t,pg.phase\n0,1\n0.5,2\n");
  ASSERT_TRUE(make_html_report(dir_, &html, &err)) << err;
  d = page_data(html);
  EXPECT_EQ(d["state"]["manifest"], false);
  EXPECT_NE(d["notes"].dump().find("manifest.json is missing"), std::string::npos);
  EXPECT_EQ(d["report"]["units"]["pg.phase"], "rad") << "units from the signals' names";
  // neither file: not a run directory
  std::filesystem::remove(dir_ + "/signals.csv");
  EXPECT_FALSE(make_html_report(dir_, &html, &err));
  EXPECT_NE(err.find("neither manifest.json nor signals.csv"), std::string::npos) << err;
}

TEST_F(ReportTest, RejectsMalformedFilesNamingThem) {
  REQUIRE_LIBRARIES();
  write("signals.csv", "t,a\n0,1\n0.5\n");
  write("manifest.json", "{}");
  std::string html, err;
  EXPECT_FALSE(make_html_report(dir_, &html, &err));
  EXPECT_NE(err.find("signals.csv: row 3 is not 2 numbers"), std::string::npos) << err;
  write("signals.csv", "t,a\n0,1\n0.5,x\n");
  EXPECT_FALSE(make_html_report(dir_, &html, &err));
  EXPECT_NE(err.find("signals.csv: row 3"), std::string::npos) << err;
  write("manifest.json", "{not json");
  EXPECT_FALSE(make_html_report(dir_, &html, &err));
  EXPECT_NE(err.find("manifest.json is not valid JSON"), std::string::npos) << err;
  EXPECT_FALSE(make_html_report(dir_ + "/missing", &html, &err));
  EXPECT_NE(err.find("missing"), std::string::npos);
}

TEST_F(ReportTest, SweepPageReadsBothSweepFormatsAndLinksEachPoint) {
  REQUIRE_LIBRARIES();
  write("p1/manifest.json", R"({"outcome":"completed","complete":true,"experiment":{"duration":2},
    "report":{"metrics":[{"name":"E","reducer":"mean","from":0,"to":null}]}})");
  write("p2/manifest.json", R"({"outcome":"fell","complete":false,"stopped_at":1.5,"experiment":{"duration":2}})");
  write("p2/metrics.json", R"({"E":null})");
  // the older format: a bare list, swept values only in the point's name
  write("sweep.json", R"([{"point":"k_h=10 /s","dir":"p1","metrics":{"E":0.5}},{"point":"k_h=100 /s","dir":"p2"}])");
  ASSERT_TRUE(is_sweep_dir(dir_));
  EXPECT_FALSE(is_sweep_dir(dir_ + "/p1"));
  std::string html, err;
  std::vector<std::string> points;
  ASSERT_TRUE(make_sweep_report(dir_, &html, &points, &err)) << err;
  EXPECT_EQ(points, (std::vector<std::string>{dir_ + "/p1", dir_ + "/p2"}));
  json d = page_data(html);
  ASSERT_EQ(d["points"].size(), 2u);
  EXPECT_EQ(d["points"][0]["report"], "p1/report.html");
  EXPECT_EQ(d["points"][1]["outcome"], "fell") << "outcome read from the point's manifest";
  EXPECT_EQ(d["compare"], "compare.html") << "two points with pages: they are overlaid beside the index";
  EXPECT_EQ(d["points"][1]["end"], 1.5);
  EXPECT_TRUE(d["points"][1]["metrics"]["E"].is_null()) << "metrics read from the point's metrics.json";
  EXPECT_EQ(d["points"][0]["windows"][0]["name"], "E");
  // the current format: {"scene", "swept", "points": [... "params" ...]}
  write("sweep.json", R"({"scene":"s.sps","swept":["k_h"],"points":[{"point":"k_h=10 /s","dir":"p1",
    "params":{"k_h":{"value":10,"text":"10 /s"}},"outcome":"completed","complete":true,"metrics":{"E":0.5}}]})");
  points.clear();
  ASSERT_TRUE(make_sweep_report(dir_, &html, &points, &err)) << err;
  d = page_data(html);
  EXPECT_EQ(d["swept"], json::array({"k_h"}));
  EXPECT_EQ(d["points"][0]["params"]["k_h"]["text"], "10 /s");
  // a point with signals but no manifest gets a (partial) page, said in its row
  write("p3/signals.csv", "t,a\n0,1\n");
  write("sweep.json", R"({"swept":["k_h"],"points":[{"point":0,"dir":"p3","params":{"k_h":{"value":1,"text":"1 /s"}}}]})");
  points.clear();
  ASSERT_TRUE(make_sweep_report(dir_, &html, &points, &err)) << err;
  EXPECT_EQ(points, (std::vector<std::string>{dir_ + "/p3"}));
  d = page_data(html);
  EXPECT_EQ(d["points"][0]["manifest_missing"], true);
  EXPECT_EQ(d["points"][0]["report"], "p3/report.html");
  write("sweep.json", R"({"points": 3})");
  EXPECT_FALSE(make_sweep_report(dir_, &html, &points, &err));
  EXPECT_NE(err.find("\"points\" is not a list"), std::string::npos) << err;
}

TEST(SignalUnit, FromTheSignalName) {
  EXPECT_EQ(signal_unit("pg.phase"), "rad");
  EXPECT_EQ(signal_unit("user_est.phase_pred"), "rad");
  EXPECT_EQ(signal_unit("robot.r_knee.angle"), "rad");
  EXPECT_EQ(signal_unit("robot.joints.angle[3]"), "rad");
  EXPECT_EQ(signal_unit("pg.omega"), "rad/s");
  EXPECT_EQ(signal_unit("robot.base.linvel[0]"), "m/s");
  EXPECT_EQ(signal_unit("robot.r_knee.velocity"), "rad/s");
  EXPECT_EQ(signal_unit("robot.base.pos[2]"), "m");
  EXPECT_EQ(signal_unit("robot.base.height"), "m");
  EXPECT_EQ(signal_unit("robot.cop[1]"), "m");
  EXPECT_EQ(signal_unit("robot.support.area"), "m^2");
  EXPECT_EQ(signal_unit("robot.r_knee.torque"), "N m");
  EXPECT_EQ(signal_unit("robot.l_foot.fz"), "N");
  EXPECT_EQ(signal_unit("cuff.force[0]"), "N");
  EXPECT_EQ(signal_unit("robot.mass"), "kg");
  EXPECT_EQ(signal_unit("pg_style.w[1]"), "1");
  EXPECT_EQ(signal_unit("user_motion.style[0]"), "1");
  EXPECT_EQ(signal_unit("err.error"), "1");
  EXPECT_EQ(signal_unit("pg_out.y[4]"), "") << "a name that does not say has no unit (labelled as unknown)";
}

TEST(ReportInfo, EventsFigureAndMetricWindows) {
  spec::Scene sc;
  sc.experiment.duration = 50;
  spec::Node observed;
  observed.name = "observed";
  spec::Value sw;
  sw.kind = spec::Value::Kind::Vector;
  sw.numbers = {25, 37.5, 80};   // 80 s: after the end, not an event
  sw.dim = spec::dims::time;
  observed.params["switch_at"] = sw;
  observed.params["blend"] = spec::Value::constant(0.5, spec::dims::time);   // a time, but not an event's name
  observed.params["start"] = spec::Value::constant(3, spec::dims::none);     // an event's name, but not a time
  sc.nodes.push_back(observed);
  spec::Oscillator pg;
  pg.name = "pg";
  pg.params["t_on"] = spec::Value::constant(15, spec::dims::time);
  sc.network.oscillators.push_back(pg);
  spec::Metric m;
  m.name = "E";
  m.from = 5;
  sc.experiment.metrics.push_back(m);
  spec::Metric lock;   // mean(abs(wrap(pg.phase - observed.phase))) [rad]
  lock.name = "lock";
  spec::Expr a, b, diff, wrap, abs;
  a.op = spec::Expr::Op::Signal; a.name = "pg.phase";
  b.op = spec::Expr::Op::Signal; b.name = "observed.phase";
  diff.op = spec::Expr::Op::Sub; diff.args = {a, b};
  wrap.op = spec::Expr::Op::Call; wrap.name = "wrap"; wrap.args = {diff};
  abs.op = spec::Expr::Op::Call; abs.name = "abs"; abs.args = {wrap};
  lock.expr = abs;
  sc.experiment.metrics.push_back(lock);
  spec::Metric work;   // integral(robot.l_knee.torque) [N m s]
  work.name = "impulse";
  work.reducer = "integral";
  work.expr.op = spec::Expr::Op::Signal;
  work.expr.name = "robot.l_knee.torque";
  sc.experiment.metrics.push_back(work);
  spec::Metric prod;   // a product of two signals: unit not known
  prod.name = "p";
  prod.expr.op = spec::Expr::Op::Mul;
  prod.expr.args = {a, work.expr};
  sc.experiment.metrics.push_back(prod);
  spec::Figure f;
  f.name = "fig9";
  f.signals = {"pg.phase", "observed.phase"};
  f.differences = true;
  sc.experiment.figures.push_back(f);
  spec::Body robot;
  robot.name = "robot";
  robot.links.resize(3);
  robot.links[0].name = "pelvis";
  robot.links[1].name = "l_knee";
  robot.links[1].parent = 0;
  robot.links[1].origin = {0, 0.1, -0.4};
  robot.links[1].shape.kind = spec::Shape::Kind::Capsule;
  robot.links[1].shape.radius = 0.05;
  robot.links[1].shape.length = 0.3;
  robot.links[1].shape_offset = {0, 0, -0.2};
  robot.links[1].joint.type = spec::Joint::Type::Revolute;
  robot.links[2].name = "r_knee";
  robot.links[2].parent = 0;
  robot.links[2].joint.type = spec::Joint::Type::Revolute;
  sc.bodies.push_back(robot);
  spec::Node pd;
  pd.kind = "pd";
  pd.name = "servo";
  spec::Value sig;
  sig.kind = spec::Value::Kind::Signal;
  sig.str = "robot";
  pd.params["body"] = sig;
  sig.str = "pg_out.y";
  pd.params["target"] = sig;
  spec::Value joints;
  joints.kind = spec::Value::Kind::SignalList;
  joints.list = {"r_knee"};
  pd.params["joints"] = joints;
  sc.nodes.push_back(pd);
  json info = report_info(sc, {{"pg.phase", 0, true}});
  ASSERT_EQ(info["references"].size(), 1u);
  EXPECT_EQ(info["references"][0]["target"], "pg_out.y");
  EXPECT_EQ(info["references"][0]["joints"][0]["name"], "r_knee");
  EXPECT_EQ(info["references"][0]["joints"][0]["index"], 1) << "r_knee is the body's second 1-DOF joint";
  ASSERT_EQ(info["events"].size(), 3u) << info["events"].dump();
  EXPECT_EQ(info["events"][0]["label"], "pg.t_on");
  EXPECT_EQ(info["events"][0]["t"], 15.0);
  EXPECT_EQ(info["events"][1]["label"], "observed.switch_at[0]");
  EXPECT_EQ(info["events"][2]["t"], 37.5);
  EXPECT_EQ(info["figures"][0]["title"], "fig9") << "a figure without a title is titled by its name";
  EXPECT_EQ(info["figures"][0]["differences"], true);
  EXPECT_EQ(info["metrics"][0]["from"], 5.0);
  EXPECT_TRUE(info["metrics"][0]["to"].is_null()) << "to the end";
  EXPECT_EQ(info["metrics"][0]["unit"], "1") << "a constant expression (the default) is dimensionless";
  EXPECT_EQ(info["metrics"][1]["unit"], "rad");
  EXPECT_EQ(info["metrics"][2]["unit"], "N m s");
  EXPECT_EQ(info["metrics"][3]["unit"], "");
  EXPECT_EQ(info["bodies"][0]["rest"]["l_knee"], json::array({0.0, 0.1, -0.4})) << "zero-pose link origins";
  EXPECT_EQ(info["bodies"][0]["rest"]["pelvis"], json::array({0.0, 0.0, 0.0}));
  ASSERT_EQ(info["bodies"][0]["shapes"].size(), 1u) << "only links with a shape";
  EXPECT_EQ(info["bodies"][0]["shapes"][0]["link"], "l_knee");
  EXPECT_EQ(info["bodies"][0]["shapes"][0]["kind"], "capsule");
  EXPECT_EQ(info["bodies"][0]["shapes"][0]["length"], 0.3);
  EXPECT_EQ(info["bodies"][0]["shapes"][0]["offset"], json::array({0.0, 0.0, -0.2}));
  EXPECT_EQ(info["units"]["pg.phase"], "rad");
  EXPECT_EQ(info["units"]["t"], "s");
}

}  // namespace
}  // namespace sp::io
