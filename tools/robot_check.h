// Imports a robot description as a new user would (`body r = urdf("file.urdf")`, nothing
// else) and, when it imports, swings it passively with its base held, in our world and in
// MuJoCo (reading our MJCF export, and reading the original URDF): the rows of the robots
// table in docs/urdf.md (tools/robots_table.cc) and the checks of tests/world/robots_test.cc.
#pragma once

#include <string>
#include <vector>

namespace sp::tools {

struct RobotResult {
  std::string file;             ///< as shown (relative to the robots folder)
  bool imported = false;        ///< the scene `body r = urdf("file")` checks and compiles
  std::vector<std::string> errors;   ///< the first line of each diagnostic, when not imported
  int urdf_links = 0, urdf_joints = 0;   ///< in the file
  int links = 0, dofs = 0;      ///< of the imported body
  int merged = 0;               ///< massless links on fixed joints merged into their parents
  int rotated = 0;              ///< links whose inertia is a full tensor (turned Bullet frame)
  double mass = 0.0;            ///< [kg]
  bool has_damping = false;     ///< some joint has <dynamics damping> > 0
  std::string mujoco_urdf;      ///< MuJoCo reading the URDF (meshes dropped): "yes", or its error
  // Passive swing with the base held, no contact, joint limits and damping off in both
  // simulators (they treat them differently: docs/urdf.md), semi-implicit Euler at 0.5 ms.
  bool compared = false;
  std::string compare_note;     ///< why not compared, or what MuJoCo said
  double seconds = 2.0;
  double diff_mjcf = -1;        ///< max |joint angle difference| [rad], MuJoCo reading our MJCF
  double diff_urdf = -1;        ///< the same, MuJoCo reading the original URDF (meshes dropped)
  double travel = 0;            ///< largest |joint angle - start| in our run [rad]
};

/// Every *.urdf under `dir`, sorted.
std::vector<std::string> find_urdfs(const std::string& dir);

/// Imports `path` as a scene in `scratch_dir` would (the file unmodified), then compares.
RobotResult check_robot(const std::string& path, const std::string& shown, const std::string& scratch_dir,
                        bool compare = true);

/// True if MuJoCo was available at build time (otherwise nothing is compared).
bool have_mujoco();

/// The markdown table of docs/urdf.md.
std::string markdown_table(const std::vector<RobotResult>& rows);

}  // namespace sp::tools
