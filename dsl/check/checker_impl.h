// Internal: the checker's state, shared by the check/*.cc files (one concern each).
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <set>

#include "dsl/check/checker.h"
#include "dsl/check/qval.h"
#include "dsl/urdf/urdf_import.h"

namespace sp::dsl {

/// One assignable key of a block (`kp_z = ...`), with the dimension `--set` values must have.
struct Field {
  std::function<void(const QVal&)> set;
  std::optional<spec::Dim> dim;  ///< set: settable from the command line as `<prefix>.<key>`
  bool name_valued = false;      ///< a name (`integrator = rk4`), settable from the command line too
};
using Fields = std::map<std::string, Field>;

class Checker {
 public:
  Checker(const Program& prog, const CheckOptions& opts, Diagnostics& diags);
  std::optional<spec::Scene> run();

  // ---- expressions (eval.cc) ------------------------------------------------------
  QVal eval(const ast::Expr& e, const Env& env);
  /// Evaluates the items of a list or tuple; false after an error.
  bool eval_items(const ast::Expr& e, const Env& env, std::vector<QVal>& out);
  /// A scalar of dimension `dim`; reports and returns nullopt otherwise.
  std::optional<spec::Expr> scalar(const QVal& v, const spec::Dim& dim, const std::string& what,
                                   bool time_varying = false);
  /// A constant scalar of dimension `dim`.
  std::optional<double> constant(const QVal& v, const spec::Dim& dim, const std::string& what);
  /// A constant 3-vector of dimension `dim`.
  std::optional<spec::Vec3> vec3(const QVal& v, const spec::Dim& dim, const std::string& what);
  /// A 3x3 matrix from a scalar (times identity), a diag(...) or a 3x3 literal.
  std::optional<spec::Mat3> mat3(const QVal& v, const spec::Dim& dim, const std::string& what);
  /// A name (bare identifier or dotted path).
  std::optional<std::string> name(const QVal& v, const std::string& what);
  /// Resolves `{var}` pieces of a name pattern.
  std::optional<std::string> resolve(const ast::NamePat& n, const Env& env);
  /// Converts a value to a time-varying expression (names become signals).
  std::optional<spec::Expr> to_expr(const QVal& v);
  void expect_dim(const QVal& v, const spec::Dim& dim, const std::string& what, bool* ok);
  /// Reports an unknown bare name: a parameter used above its declaration, a unit misspelt
  /// (`rad/sec`), or the nearest known names.
  void unknown_name(const std::string& n, const spec::Span& at);

  // ---- blocks (fields.cc) -----------------------------------------------------------
  /// Dispatches the assignments of a block to `fields` (expanding for loops, reporting
  /// unknown and repeated keys); other statements go to `other`, which returns false for
  /// "not allowed here". `prefix` non-empty: keys are settable as `prefix.key`.
  void assign_block(const std::vector<ast::Stmt>& block, const Env& env, const std::string& where,
                    const Fields& fields, const std::string& prefix,
                    const std::function<bool(const ast::Stmt&, const Env&)>& other);
  /// Runs `fn(key, stmt, env)` for each `key = value` of a block (loops expanded); other
  /// statements go to `other`, which returns false for "not allowed in `where`".
  void each_assignment(const std::vector<ast::Stmt>& block, const Env& env, const std::string& where,
                       const std::function<bool(const ast::Stmt&, const Env&)>& other,
                       const std::function<void(const std::string&, const ast::Stmt&, const Env&)>& fn);
  /// Records `key` as set at `at`; reports and returns false when it was set before.
  bool first_setting(std::map<std::string, spec::Span>& seen, const std::string& key, const spec::Span& at,
                     const std::string& where);
  /// Runs `fn` for each statement of a block, with `for` loops expanded.
  void each_stmt(const std::vector<ast::Stmt>& block, const Env& env,
                 const std::function<void(const ast::Stmt&, const Env&)>& fn);
  /// Expands one `for` statement, running `fn` on each statement of its body per item.
  void for_loop(const ast::Stmt& s, const Env& env, const std::function<void(const ast::Stmt&, const Env&)>& fn);
  /// The value of a settable `path`: the `--set` override if given, else the file's.
  QVal settable(const std::string& path, const ast::Expr* file_value, const Env& env,
                const std::optional<spec::Dim>& dim);
  struct Override;
  void check_frequency_units(const std::string& path, const ast::Expr& file_value, const Override& o,
                             const QVal& value);
  void not_allowed(const ast::Stmt& s, const std::string& where);
  bool expansion_budget(const spec::Span& at);

  // ---- scene sections (scene.cc, body.cc, nodes.cc, network.cc, experiment.cc) -------
  void top_statement(const ast::Stmt& s, const Env& env);
  void param(const ast::Stmt& s, const Env& env);
  void world(const ast::Stmt& s, const Env& env);
  void ground(const ast::Stmt& s, const Env& env);
  void integrator(const ast::Stmt& s, const Env& env);
  void body(const ast::Stmt& s, const Env& env);
  void body_statement(spec::Body& b, const ast::Stmt& s, const Env& env);
  void link(spec::Body& b, const ast::Stmt& s, const Env& env);
  void joint(spec::Link& l, const QVal& v, const Env& env);
  void shape(spec::Link& l, const QVal& v);
  void finish_body(spec::Body& b);
  // URDF bodies (urdf_body.cc): loads the file's links into b; false after errors.
  bool urdf_body(spec::Body& b, const ast::Expr& call);
  /// Handles a URDF body's own settings (`mass_scale`); false for any other statement.
  bool urdf_setting(spec::Body& b, const ast::Stmt& s, const Env& env);
  void urdf_finish(spec::Body& b);
  void unique_body_signals(const spec::Body& b);
  void coupling(const ast::Stmt& s, const Env& env);
  void node(const ast::Stmt& s, const Env& env);
  void schema_params(const spec::NodeSchema& schema, const std::string& owner,
                     const std::vector<ast::Stmt>& block, const Env& env, const spec::Span& at,
                     std::map<std::string, spec::Value>& out,
                     const std::function<bool(const ast::Stmt&, const Env&)>& other);
  std::optional<spec::Value> schema_value(const spec::ParamSchema& p, const QVal& v, const std::string& what);
  void oscillator(const ast::Stmt& s, const Env& env);
  void osc_input(spec::Oscillator& o, const ast::Stmt& s, const Env& env);
  void style(const ast::Stmt& s, const Env& env);
  void custom_type(const ast::Stmt& s, const Env& env);
  void experiment(const ast::Stmt& s, const Env& env);
  void figure(const ast::Stmt& s, const Env& env, spec::Experiment& x);
  Field signal_list(std::vector<std::string>* out, const std::string& what);
  QVal gain_value(const std::string& owner, const ast::Stmt& s, const Env& env);
  /// Reports a gain name used twice in one oscillator or style (false then, or when unresolved).
  bool unique_gain_name(const ast::Stmt& x, const Env& env, std::set<std::string>& seen, const std::string& owner);

  // ---- names and references (refs.cc) -------------------------------------------------
  /// Claims a unique entity name (body, node, oscillator, style) or reports a duplicate.
  bool claim(const std::string& n, const spec::Span& at, const std::string& what);
  /// Defers a check that `n` names a signal (validated once every entity is known).
  void want_signal(const std::string& n, const spec::Span& at, bool entity_ok = false);
  /// Defers a check that `body.link` (or `body.link.point`) exists.
  void want_link(const std::string& n, const spec::Span& at);
  void check_signals();
  void contact_signal(const spec::Body& body, const std::string& member, const std::string& signal, const spec::Span& at);
  void check_overrides_and_sweeps();
  std::string span_text(const spec::Span& s) const;

  const Program& prog_;
  CheckOptions opts_;
  Diagnostics& diags_;
  const spec::SchemaRegistry& reg_;
  spec::Scene scene_;
  Env globals_;
  std::map<std::string, const ast::Stmt*> templates_;
  std::map<std::string, spec::Span> declared_params_;   ///< top-level `param` names (plain ones), for messages
  std::map<std::string, spec::Span> entities_;        ///< every claimed name
  std::map<std::string, std::vector<std::string>> outputs_;  ///< entity -> output names
  std::set<std::string> seen_sections_;               ///< world, ground, integrator, experiment
  struct Ref { std::string name; spec::Span span; bool entity_ok; bool link; };
  std::vector<Ref> refs_;
  struct Override {
    std::string value;
    ast::ExprP expr;
    spec::Span span;
    bool used = false;
  };
  std::map<std::string, Override> overrides_;
  struct Settable { std::optional<spec::Dim> dim; spec::Span span; };
  std::map<std::string, Settable> settables_;
  struct ParentRef { int link; std::string name; spec::Span span; };
  std::vector<ParentRef> parents_;   ///< of the body being checked
  struct LinkRef { size_t coupling; bool side_a; std::string name; spec::Span span; };
  std::vector<LinkRef> link_refs_;   ///< coupling ends, resolved once every body is known
  struct SweepCheck { std::string path; std::vector<QVal> values; spec::Span span; };
  std::vector<SweepCheck> sweeps_;
  std::set<std::string> urdf_links_;   ///< of the URDF body being checked, not yet overridden
  std::vector<UrdfProblem> urdf_problems_;   ///< deferred to urdf_finish (after the block's overrides)
  struct UrdfSet { bool mass = false, inertia = false, shape = false; };
  std::map<std::string, UrdfSet> urdf_set_;   ///< what the block set on each URDF link
  std::set<std::string> failed_bodies_;       ///< bodies whose URDF did not import: no follow-on errors
  std::string urdf_note_;              ///< "in the URDF body ... at file:line:col"
  std::optional<double> mass_scale_;
  std::vector<spec::SourceFile> urdf_files_;   ///< URDF files read (manifest hashes)
  bool in_custom_type_ = false;   ///< unknown dotted names are errors, not signals
  long expansions_ = 0;
  bool expansion_reported_ = false;
};

/// "1:12" for notes.
std::string at_text(const spec::Span& s);
/// "1:12", or "file:1:12" when `s` is in another file than `from` (a URDF's link, an import).
std::string at_text(const spec::Span& s, const spec::Span& from);

}  // namespace sp::dsl
