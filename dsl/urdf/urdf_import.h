// URDF -> checked body (spec::Body), the front-end stage behind `body x = urdf("file.urdf")`.
// The file is parsed by urdfdom (Debian liburdfdom-dev); TinyXML, which urdfdom parses with,
// gives the line of every element so that each problem names the URDF's file:line. No
// Bullet here: the result is the same spec a scene-language body produces (docs/urdf.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dsl/source/diagnostics.h"
#include "dsl/spec/body.h"

namespace sp::dsl {

/// A problem of a URDF link that the scene's block can fix: a collision geometry stylephase
/// cannot use (fixed by the link's `shape`), a mass (by `mass`), an inertia (by `inertia`).
/// The checker reports it after the block, unless the block set what fixes it.
struct UrdfProblem {
  enum class Fix { Shape, Mass, Inertia };
  Fix fix = Fix::Shape;
  std::string link;
  spec::Span span;       ///< the element in the URDF
  std::string message;
};
using UrdfShapeProblem = UrdfProblem;

/// A link with no mass on a fixed joint, merged into the link it is fixed to (as MuJoCo's
/// and Pinocchio's URDF readers do); its frame origin is kept as a point of that name.
struct UrdfMerge {
  std::string link, into;
};

struct UrdfBody {
  spec::Body body;       ///< links parent-first in file order; spans point into the URDF
  std::vector<UrdfProblem> shape_problems;   ///< deferred problems (all kinds, see UrdfProblem)
  std::vector<UrdfMerge> merged;
  std::vector<std::string> meshes;   ///< mesh files the URDF names, resolved (they exist)
  std::string text;      ///< the file's contents (its SHA-256 goes into the manifest)
  bool ok = true;        ///< false: errors were reported that the scene cannot fix (the
                         ///< deferred problems are still listed, to be reported in the same pass)
};

/// Where `package://` and relative mesh paths are looked for, besides the URDF's own folder
/// and its parents: ROS_PACKAGE_PATH (read by import_urdf) and the scene's folder.
struct UrdfSearch {
  std::vector<std::string> package_path;   ///< folders holding packages (ROS_PACKAGE_PATH)
  std::string scene_dir;                   ///< the folder of the scene that asks for the file
};

/// The ROS_PACKAGE_PATH environment variable, split at ':'.
std::vector<std::string> ros_package_path();

/// Resolves a URDF mesh filename (`package://pkg/path`, `file:///abs`, absolute or relative to
/// the URDF's folder or the scene's) to an existing file; empty if none exists. `tried` gets
/// the candidates looked at.
std::string resolve_mesh(const std::string& filename, const std::string& urdf_path, const UrdfSearch& search,
                         std::vector<std::string>* tried = nullptr);

/// Reads the URDF file `path`. Every problem is reported at the URDF's file:line with the note
/// `origin_note` (where the scene asked for it), all in one pass; nullopt when the file cannot
/// be read as a URDF at all, `ok` false after other errors (deferred problems: UrdfProblem).
std::optional<UrdfBody> import_urdf(const std::string& path, const std::string& origin_note, Diagnostics& diags,
                                    const UrdfSearch& search = {});

/// The same for URDF text known as `path` (tests, fuzzing).
std::optional<UrdfBody> import_urdf_text(const std::string& text, const std::string& path,
                                         const std::string& origin_note, Diagnostics& diags,
                                         const UrdfSearch& search = {});

}  // namespace sp::dsl
