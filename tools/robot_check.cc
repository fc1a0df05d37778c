#include "tools/robot_check.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/export/export.h"
#include "dsl/load.h"
#include "engine/plugin/signals.h"
#include "engine/world/world.h"
#include "engine/world/world_model.h"

#ifdef SP_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace sp::tools {
namespace {

namespace fs = std::filesystem;

// The build context of a world without nodes: its signals go into a table, errors into a list.
class Context : public engine::BuildContext {
 public:
  explicit Context(const spec::Scene& s) : scene_(s) {}
  engine::SignalSlot output(const std::string& node, const std::string& output, int size, bool phase,
                            const spec::Span& span) override {
    return table.add(node + "." + output, size, phase, span);
  }
  engine::InputId input(const std::string& signal, int, const spec::Span&) override {
    errors.push_back("the robot check has no input '" + signal + "'");
    return -1;
  }
  void error(const spec::Span&, const std::string& message) override { errors.push_back(message); }
  const spec::Scene& scene() const override { return scene_; }
  std::string resolve_path(const std::string& path, const spec::Span&) const override { return path; }
  engine::SignalTable table;
  std::vector<std::string> errors;

 private:
  const spec::Scene& scene_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The URDF without its mesh geometry (MuJoCo 2.2 reads no DAE and strips mesh paths):
// every <visual> and <collision> element holding a <mesh> is dropped. Dynamics unchanged.
std::string without_meshes(std::string text) {
  for (const char* tag : {"visual", "collision"}) {
    const std::string open = std::string("<") + tag, close = std::string("</") + tag + ">";
    for (size_t a = 0; (a = text.find(open, a)) != std::string::npos;) {
      const char next = a + open.size() < text.size() ? text[a + open.size()] : '\0';
      if (next != '>' && next != ' ' && next != '\n' && next != '\t' && next != '/') {
        a += open.size();
        continue;
      }
      const size_t gt = text.find('>', a);
      if (gt != std::string::npos && text[gt - 1] == '/') {   // <visual/>
        a = gt;
        continue;
      }
      const size_t b = text.find(close, a);
      if (b == std::string::npos) break;
      if (text.substr(a, b - a).find("<mesh") != std::string::npos) text.erase(a, b + close.size() - a);
      else a = b;
    }
  }
  return text;
}

}  // namespace

std::vector<std::string> find_urdfs(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".urdf") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool have_mujoco() {
#ifdef SP_HAVE_MUJOCO
  return true;
#else
  return false;
#endif
}

RobotResult check_robot(const std::string& path, const std::string& shown, const std::string& scratch_dir,
                        bool compare) {
  RobotResult r;
  r.file = shown;
  const std::string text = slurp(path);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);   // urdfdom's warnings (undefined materials)
  if (urdf::ModelInterfaceSharedPtr m = urdf::parseURDF(text)) {
    r.urdf_links = static_cast<int>(m->links_.size());
    r.urdf_joints = static_cast<int>(m->joints_.size());
    for (const auto& [_, j] : m->joints_)
      if (j->dynamics && j->dynamics->damping > 0) r.has_damping = true;
  }
  fs::create_directories(scratch_dir);
  const std::string urdf_file = (fs::path(scratch_dir) / "robot_check.urdf").string();
  std::ofstream(urdf_file) << without_meshes(text);
#ifdef SP_HAVE_MUJOCO
  {
    char buf[1000] = "";
    mjModel* m = mj_loadXML(urdf_file.c_str(), nullptr, buf, sizeof buf);
    r.mujoco_urdf = m ? "yes" : buf;
    if (m) mj_deleteModel(m);
  }
#endif
  const std::string scene_path = (fs::path(scratch_dir) / "robot_check.sps").string();
  const std::string scene_text = "body r = urdf(\"" + fs::absolute(path).lexically_normal().string() + "\")\n";
  dsl::LoadResult lr = dsl::load_scene_text(scene_text, scene_path);
  if (!lr.ok()) {
    for (const auto& d : lr.diagnostics.list()) r.errors.push_back(d.message);
    if (r.errors.empty()) r.errors.push_back("the scene did not load");
    return r;
  }
  spec::Scene scene = *lr.scene;
  {
    Context ctx(scene);
    auto model = world::compile_world(scene, ctx);
    if (!model || !ctx.errors.empty()) {
      r.errors = ctx.errors;
      if (r.errors.empty()) r.errors.push_back("the world did not compile");
      return r;
    }
    const world::BodyModel& b = model->bodies[0];
    r.imported = true;
    r.links = static_cast<int>(b.links.size());
    r.dofs = static_cast<int>(b.joints.size());
    r.mass = b.total_mass;
    for (const auto& l : b.links) r.rotated += l.rotated ? 1 : 0;
    r.merged = r.urdf_links - r.links - (scene.bodies[0].fixed_base ? 1 : 0);   // a `world` root is not a link
  }
  if (!compare) return r;
#ifndef SP_HAVE_MUJOCO
  r.compare_note = "MuJoCo not available";
  return r;
#else
  // The passive swing: base held, no contact, every joint released 0.1 to 0.3 rad from zero.
  spec::Body& body = scene.bodies[0];
  body.fixed_base = true;
  int k = 0;
  for (auto& l : body.links) {
    l.joint.limited = false;
    l.joint.damping = 0.0;
    if (l.joint.type == spec::Joint::Type::Revolute || l.joint.type == spec::Joint::Type::Prismatic) {
      l.joint.initial = (k % 2 ? -1 : 1) * (0.1 + 0.2 * (k % 5) / 4.0);
      ++k;
    }
  }
  scene.ground.model = spec::Ground::Model::None;
  scene.experiment.step = 0.5e-3;
  Context ctx(scene);
  auto model = world::compile_world(scene, ctx);
  if (!model || !ctx.errors.empty()) {
    r.compare_note = "the held robot did not compile";
    return r;
  }
  world::WorldSim sim(*model);
  std::vector<double> signals(ctx.table.total_size(), 0.0), state(sim.state_size());
  const std::vector<engine::SignalSlot> inputs;
  const world::BodyModel& b = model->bodies[0];
  struct Mj {
    mjModel* m = nullptr;
    mjData* d = nullptr;
    std::string error;
    std::vector<int> qpos;
    ~Mj() {
      if (d) mj_deleteData(d);
      if (m) mj_deleteModel(m);
    }
  } mjcf, urdf;
  auto open = [&](Mj& mj, const std::string& file, const std::string& prefix) {
    char buf[1000] = "";
    mj.m = mj_loadXML(file.c_str(), nullptr, buf, sizeof buf);
    if (!mj.m) {
      mj.error = buf;
      return;
    }
    mj.m->opt.disableflags |= mjDSBL_CONTACT;
    mj.m->opt.timestep = 0.5e-3;
    mj.m->opt.integrator = mjINT_EULER;
    mj.m->opt.gravity[0] = scene.gravity[0];
    mj.m->opt.gravity[1] = scene.gravity[1];
    mj.m->opt.gravity[2] = scene.gravity[2];
    for (int j = 0; j < mj.m->njnt; ++j) mj.m->jnt_limited[j] = 0;
    for (int v = 0; v < mj.m->nv; ++v) {
      mj.m->dof_damping[v] = 0;
      mj.m->dof_frictionloss[v] = 0;
    }
    mj.d = mj_makeData(mj.m);
    for (const auto& j : b.joints) {
      const int id = mj_name2id(mj.m, mjOBJ_JOINT, (prefix + j.name).c_str());
      if (id < 0) {
        mj.error = "no joint " + prefix + j.name;
        return;
      }
      mj.qpos.push_back(mj.m->jnt_qposadr[id]);
      mj.d->qpos[mj.qpos.back()] = j.initial;
    }
    if (mj.m->nv != b.n_dofs) mj.error = "MuJoCo has " + std::to_string(mj.m->nv) + " dofs";
  };
  std::string err;
  auto xml = dsl::scene_to_mjcf(scene, shown, &err);
  const std::string mjcf_file = (fs::path(scratch_dir) / "robot_check.xml").string();
  std::ofstream(mjcf_file) << (xml ? *xml : "");
  open(mjcf, mjcf_file, "r.");
  open(urdf, urdf_file, "");
  sim.initial_state(state);
  sim.load_state(state);
  const bool use_mjcf = mjcf.error.empty(), use_urdf = urdf.error.empty();
  r.diff_mjcf = use_mjcf ? 0 : -1;
  r.diff_urdf = use_urdf ? 0 : -1;
  if (!use_mjcf) r.compare_note += "MuJoCo could not read our MJCF: " + mjcf.error + ". ";
  if (!use_urdf) r.compare_note += "MuJoCo could not read the URDF: " + urdf.error + ". ";
  const int steps = static_cast<int>(std::lround(r.seconds / 0.5e-3));
  for (int n = 0; n < steps; ++n) {
    const engine::StepStatus st = sim.step(n * 0.5e-3, 0.5e-3, signals, inputs);
    if (!st.ok) {
      r.compare_note += "our world: " + st.message + ". ";
      r.diff_mjcf = r.diff_urdf = -1;
      return r;
    }
    if (use_mjcf) mj_step(mjcf.m, mjcf.d);
    if (use_urdf) mj_step(urdf.m, urdf.d);
    sim.save_state(state);
    for (size_t j = 0; j < b.joints.size(); ++j) {
      const double q = state[b.state_offset + 13 + b.joints[j].cfg];
      r.travel = std::max(r.travel, std::abs(q - b.joints[j].initial));
      if (use_mjcf) r.diff_mjcf = std::max(r.diff_mjcf, std::abs(q - mjcf.d->qpos[mjcf.qpos[j]]));
      if (use_urdf) r.diff_urdf = std::max(r.diff_urdf, std::abs(q - urdf.d->qpos[urdf.qpos[j]]));
    }
  }
  r.compared = use_mjcf || use_urdf;
  return r;
#endif
}

// One line without table separators.
std::string clean(std::string e) {
  for (char& c : e)
    if (c == '|') c = '/';
    else if (c == '\n') c = ' ';
  while (!e.empty() && e.back() == ' ') e.pop_back();
  return e;
}

std::string markdown_table(const std::vector<RobotResult>& rows) {
  auto g = [](double v) {
    if (v < 0) return std::string("-");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1e", v);
    return std::string(buf);
  };
  std::string out =
      "| URDF | imported unmodified | URDF links / joints | body links / DOF | merged links | full-tensor links | "
      "mass [kg] | 2 s passive swing, base held: max \\|dq\\| vs MuJoCo reading our MJCF / the URDF [rad] | "
      "why not | MuJoCo reads the URDF |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    char mass[32];
    std::snprintf(mass, sizeof mass, "%.2f", r.mass);
    // The errors grouped by what they say ("link 'x': the ..." -> "the ...", with x named).
    std::vector<std::pair<std::string, std::vector<std::string>>> groups;
    for (const auto& e : r.errors) {
      std::string what = e, who;
      const size_t q1 = e.find('\''), q2 = q1 == std::string::npos ? q1 : e.find('\'', q1 + 1);
      if (q2 != std::string::npos && q1 < 8) {
        who = e.substr(q1 + 1, q2 - q1 - 1);
        what = e.substr(0, q1) + "X" + e.substr(q2 + 1);
      }
      auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == what; });
      if (it == groups.end()) groups.push_back({what, {who}});
      else it->second.push_back(who);
    }
    std::string why;
    for (const auto& [what, who] : groups) {
      if (!why.empty()) why += "; ";
      if (who.size() == 1) {
        std::string one = what;
        const size_t x = one.find('X');
        if (!who[0].empty() && x != std::string::npos) one.replace(x, 1, "'" + who[0] + "'");
        why += one;
        continue;
      }
      why += std::to_string(who.size()) + " times: " + what + " (X: ";
      for (size_t i = 0; i < who.size() && i < 3; ++i) why += (i ? ", " : "") + who[i];
      why += who.size() > 3 ? ", ...)" : ")";
    }
    why = clean(why);
    if (r.imported && !r.compare_note.empty()) why = clean(r.compare_note);
    out += "| `" + r.file + "` | " + (r.imported ? "yes" : "**no**") + " | " + std::to_string(r.urdf_links) + " / " +
           std::to_string(r.urdf_joints) + " | " + (r.imported ? std::to_string(r.links) + " / " + std::to_string(r.dofs) : "-") +
           " | " + (r.imported ? std::to_string(r.merged) : "-") + " | " + (r.imported ? std::to_string(r.rotated) : "-") +
           " | " + (r.imported ? std::string(mass) : "-") + " | " +
           (r.compared ? g(r.diff_mjcf) + " / " + g(r.diff_urdf) : "-") + " | " + why + " | " +
           (r.mujoco_urdf.empty() ? std::string("-") : clean(r.mujoco_urdf)) + " |\n";
  }
  return out;
}

}  // namespace sp::tools
