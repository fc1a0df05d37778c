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

/// A link whose URDF collision geometry stylephase cannot use (a mesh, a rotated box, several
/// shapes). It is an error unless the scene sets the link's `shape` itself.
struct UrdfShapeProblem {
  std::string link;
  spec::Span span;       ///< the <collision> element in the URDF
  std::string message;
};

struct UrdfBody {
  spec::Body body;       ///< links parent-first in file order; spans point into the URDF
  std::vector<UrdfShapeProblem> shape_problems;
  std::string text;      ///< the file's contents (its SHA-256 goes into the manifest)
};

/// Reads the URDF file `path`. Every problem is reported at the URDF's file:line with the note
/// `origin_note` (where the scene asked for it); nullopt after any error except shape problems.
std::optional<UrdfBody> import_urdf(const std::string& path, const std::string& origin_note, Diagnostics& diags);

/// The same for URDF text known as `path` (tests, fuzzing).
std::optional<UrdfBody> import_urdf_text(const std::string& text, const std::string& path,
                                         const std::string& origin_note, Diagnostics& diags);

}  // namespace sp::dsl
