// Bodies from URDF files: `body exo = urdf("robot.urdf") { overrides }` (docs/urdf.md).
// The URDF's links become the body's links; the block then applies the scene's own settings
// on top: body settings (position, fixed_base, ...), `link NAME { ... }` for a URDF link
// (points, contacts, shape, joint settings, mass), new links, and `mass_scale`.
#include <filesystem>

#include "dsl/check/checker_impl.h"
#include "dsl/spec/sha256.h"
#include "dsl/units/units.h"
#include "dsl/source/source_registry.h"
#include "dsl/urdf/urdf_import.h"

namespace sp::dsl {

bool Checker::urdf_body(spec::Body& b, const ast::Expr& call) {
  urdf_links_.clear();
  urdf_problems_.clear();
  urdf_set_.clear();
  mass_scale_.reset();
  if (call.args.size() != 1 || !call.args[0].name.empty() || call.args[0].value->kind != ast::Expr::Kind::String) {
    diags_.error(call.span, "a URDF body is written `urdf(\"path/robot.urdf\")` (the path relative to this file)");
    return false;
  }
  const ast::Expr& arg = *call.args[0].value;
  namespace fs = std::filesystem;
  const fs::path rel(arg.text);
  const std::string path =
      (rel.is_absolute() ? rel : fs::path(call.span.file).parent_path() / rel).lexically_normal().string();
  urdf_note_ = "in the URDF body '" + b.name + "' at " + call.span.file + ":" + at_text(call.span);
  const std::string& note = urdf_note_;
  std::string err;
  auto text = read_file(path, size_t(16) << 20, &err);
  if (!text) {
    diags_.error(arg.span, err);
    return false;
  }
  UrdfSearch search;
  search.package_path = ros_package_path();
  search.scene_dir = fs::path(call.span.file).parent_path().string();
  auto imported = import_urdf_text(*text, path, note, diags_, search);
  if (!imported) return false;
  if (!imported->ok) {
    // The rest of the file's problems, in the same pass (the body is not built).
    for (const auto& p : imported->shape_problems) diags_.error(p.span, p.message, {urdf_note_});
    return false;
  }
  for (auto& l : imported->body.links) urdf_links_.insert(l.name);
  urdf_problems_ = std::move(imported->shape_problems);
  b.fixed_base = imported->body.fixed_base;
  b.base_pos = imported->body.base_pos;
  b.links = std::move(imported->body.links);
  for (const auto& f : urdf_files_)
    if (f.path == path) return true;
  urdf_files_.push_back({path, spec::sha256_hex(*text)});
  return true;
}

bool Checker::urdf_setting(spec::Body& b, const ast::Stmt& s, const Env& env) {
  if (s.kind != ast::Stmt::Kind::Assign || s.name.raw() != "mass_scale") return false;
  QVal v = eval(*s.value, env);
  if (!v.ok()) return true;
  auto x = constant(v, spec::dims::none, "mass_scale");
  if (!x) return true;
  if (mass_scale_) diags_.error(s.name.span, "'mass_scale' set twice in body '" + b.name + "'");
  else if (!(*x > 0)) diags_.error(v.span, "'mass_scale' must be positive, got " + number_text(*x));
  else mass_scale_ = *x;
  return true;
}

// The URDF's problems that the block can fix, checked after it: a contact shape it cannot
// use (fixed by the link's `shape`), a mass (by `mass`, or for the base by `fixed_base`),
// an inertia (by `inertia`).
void Checker::urdf_finish(spec::Body& b) {
  for (const auto& p : urdf_problems_) {
    const UrdfSet set = urdf_set_.count(p.link) ? urdf_set_.at(p.link) : UrdfSet{};
    const bool base = b.find_link(p.link) == 0;
    std::string fix;
    switch (p.fix) {
      case UrdfProblem::Fix::Shape:
        if (set.shape) continue;
        fix = "set the link's contact shape in the scene: `link " + p.link + " { shape = box(...) }` (or `none`)";
        break;
      case UrdfProblem::Fix::Mass:
        if (set.mass && set.inertia) continue;
        if (set.mass) {   // a new mass scales the URDF's inertia, if it has one
          const auto& I = b.links[b.find_link(p.link)].inertia;
          if (I[0] + I[4] + I[8] > 0) continue;
        }
        if (base && b.fixed_base) continue;
        fix = "set it in the scene: `link " + p.link + " { mass = ... kg; inertia = [...] kg*m^2 }`" +
              std::string(base ? ", or `fixed_base = true`" : "");
        break;
      case UrdfProblem::Fix::Inertia:
        if (set.inertia) continue;
        fix = "set it in the scene: `link " + p.link + " { inertia = [...] kg*m^2 }`";
        break;
    }
    diags_.error(p.span, p.message, {fix, urdf_note_});
  }
  if (mass_scale_)
    for (auto& l : b.links) {
      l.mass *= *mass_scale_;
      for (double& x : l.inertia) x *= *mass_scale_;
    }
}

}  // namespace sp::dsl
