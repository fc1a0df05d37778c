// `stylephase completion bash|zsh`: a shell completion script, written from the program's own
// subcommands and options (so it cannot fall behind them). Scene arguments complete to
// directories and *.sps files.  Install: cmake/Install.cmake puts both under share/.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "cli/commands.h"

namespace sp::cli {
namespace {

struct Sub {
  std::string name, description;
  std::vector<std::string> options;   // --long and -s names
  std::vector<std::string> words;     // fixed values of its argument ("" : files)
};

std::vector<Sub> describe_app(const CLI::App& app) {
  std::vector<Sub> subs;
  for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; })) {
    Sub sub{s->get_name(), s->get_description(), {}};
    std::set<std::string> seen;
    for (const CLI::Option* o : s->get_options()) {
      for (const auto& n : o->get_lnames())
        if (seen.insert("--" + n).second) sub.options.push_back("--" + n);
      for (const auto& n : o->get_snames())
        if (seen.insert("-" + n).second) sub.options.push_back("-" + n);
    }
    if (sub.name == "completion") sub.words = {"bash", "zsh"};   // this command's own argument
    subs.push_back(sub);
  }
  return subs;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : " ") + s;
  return out;
}

std::string quote_zsh(std::string s) {   // for '...' inside _describe's array
  std::string out;
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else if (c == ':') out += "\\:";
    else out += c;
  }
  return out;
}

std::string bash_script(const std::vector<Sub>& subs) {
  std::vector<std::string> names;
  for (const auto& s : subs) names.push_back(s.name);
  std::string out =
      "# bash completion for stylephase (written by `stylephase completion bash`)\n"
      "_stylephase() {\n"
      "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" sub=\"\" opts=\"\" words=\"\" i\n"
      "  COMPREPLY=()\n"
      "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
      "    case \"${COMP_WORDS[i]}\" in -*) ;; *) sub=\"${COMP_WORDS[i]}\"; break ;; esac\n"
      "  done\n"
      "  if [[ -z \"$sub\" ]]; then\n"
      "    COMPREPLY=($(compgen -W \"" + join(names) + " --help --version\" -- \"$cur\"))\n"
      "    return 0\n"
      "  fi\n"
      "  case \"$sub\" in\n";
  for (const auto& s : subs)
    out += "    " + s.name + ") opts=\"" + join(s.options) + "\"; words=\"" + join(s.words) + "\" ;;\n";
  out += "  esac\n"
         "  if [[ \"$cur\" == -* ]]; then\n"
         "    COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
         "  elif [[ -n \"$words\" ]]; then\n"
         "    COMPREPLY=($(compgen -W \"$words\" -- \"$cur\"))\n"
         "  else\n"
         "    local IFS=$'\\n'\n"
         "    compopt -o filenames 2>/dev/null\n"
         "    COMPREPLY=($(compgen -d -- \"$cur\") $(compgen -f -X '!*.sps' -- \"$cur\"))\n"
         "  fi\n"
         "  return 0\n"
         "}\n"
         "complete -F _stylephase stylephase\n";
  return out;
}

std::string zsh_script(const std::vector<Sub>& subs) {
  std::string out =
      "#compdef stylephase\n"
      "# zsh completion for stylephase (written by `stylephase completion zsh`)\n"
      "_stylephase() {\n"
      "  local -a subcommands opts values\n"
      "  subcommands=(\n";
  for (const auto& s : subs) out += "    '" + quote_zsh(s.name) + ":" + quote_zsh(s.description) + "'\n";
  out += "  )\n"
         "  if (( CURRENT == 2 )); then\n"
         "    _describe -t commands 'stylephase subcommand' subcommands\n"
         "    return\n"
         "  fi\n"
         "  case ${words[2]} in\n";
  for (const auto& s : subs)
    out += "    " + s.name + ") opts=(" + join(s.options) + "); values=(" + join(s.words) + ") ;;\n";
  out += "  esac\n"
         "  if [[ ${words[CURRENT]} == -* ]]; then\n"
         "    compadd -a opts\n"
         "  elif (( ${#values} )); then\n"
         "    compadd -a values\n"
         "  else\n"
         "    _files -g '*.sps'\n"
         "  fi\n"
         "}\n"
         "if [[ $zsh_eval_context[-1] == loadautofunc ]]; then _stylephase \"$@\"; else compdef _stylephase stylephase; fi\n";
  return out;
}

}  // namespace

void add_completion_command(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("completion", "Print a shell completion script (bash or zsh)");
  auto shell = std::make_shared<std::string>();
  sub->add_option("shell", *shell, "bash or zsh")->required()->check(CLI::IsMember({"bash", "zsh"}));
  sub->callback([&app, shell, exit_code] {
    const auto subs = describe_app(app);
    const std::string text = *shell == "bash" ? bash_script(subs) : zsh_script(subs);
    std::fwrite(text.data(), 1, text.size(), stdout);
    *exit_code = 0;
  });
}

/// The closest subcommand name to `word` (edit distance), or "" if none is close.
std::string nearest_subcommand(const CLI::App& app, const std::string& word) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      std::swap(prev, cur);
    }
    return prev[b.size()];
  };
  std::string best;
  size_t best_d = 0;
  for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::string& n = s->get_name();
    size_t d = distance(word, n);
    // A prefix ("exp" for "export") counts as close.
    if (n.compare(0, word.size(), word) == 0 && !word.empty()) d = 1;
    if (best.empty() || d < best_d) { best = n; best_d = d; }
  }
  const size_t limit = std::max<size_t>(2, word.size() / 2);
  return best_d <= limit ? best : std::string();
}

}  // namespace sp::cli
