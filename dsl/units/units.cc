#include "dsl/units/units.h"

#include "dsl/source/suggest.h"

#include <cmath>
#include <map>
#include <cstdio>
#include <utility>

namespace sp::dsl {

namespace {
struct Entry {
  const char* name;
  double factor;
  spec::Dim dim;
};
const Entry kUnits[] = {
    {"m", 1.0, {1, 0, 0}},      {"cm", 1e-2, {1, 0, 0}},  {"mm", 1e-3, {1, 0, 0}},
    {"km", 1e3, {1, 0, 0}},     {"kg", 1.0, {0, 1, 0}},   {"g", 1e-3, {0, 1, 0}},
    {"s", 1.0, {0, 0, 1}},      {"ms", 1e-3, {0, 0, 1}},  {"us", 1e-6, {0, 0, 1}},
    {"min", 60.0, {0, 0, 1}},   {"Hz", 1.0, {0, 0, -1}},  {"kHz", 1e3, {0, 0, -1}},
    {"rad", 1.0, {0, 0, 0}},    {"deg", M_PI / 180.0, {0, 0, 0}},
    {"N", 1.0, {1, 1, -2}},     {"kN", 1e3, {1, 1, -2}},  {"W", 1.0, {2, 1, -3}},
    {"J", 1.0, {2, 1, -2}},
};
}  // namespace

std::optional<Unit> find_unit(const std::string& name) {
  for (const auto& e : kUnits)
    if (name == e.name) return Unit{e.factor, e.dim};
  return std::nullopt;
}

std::vector<std::string> unit_names() {
  std::vector<std::string> out;
  for (const auto& e : kUnits) out.push_back(e.name);
  return out;
}

namespace {
// Unit names people write that are not units of the language, with the unit meant.
const std::map<std::string, std::string> kUnitAliases = {
    {"sec", "s"},      {"secs", "s"},         {"second", "s"},    {"seconds", "s"},  {"msec", "ms"},  {"hz", "Hz"},
    {"khz", "kHz"},    {"meter", "m"},        {"meters", "m"},    {"metre", "m"},    {"metres", "m"}, {"mins", "min"},
    {"minute", "min"}, {"minutes", "min"},    {"kilogram", "kg"}, {"kgs", "kg"},     {"newton", "N"}, {"radian", "rad"},
    {"radians", "rad"}, {"degree", "deg"},    {"degrees", "deg"}, {"rads", "rad"},   {"grams", "g"},  {"watt", "W"},
    {"joule", "J"},    {"Nm", "N*m"}};
}  // namespace

bool is_unit_alias(const std::string& word) { return kUnitAliases.count(word) > 0; }

std::vector<std::string> unit_notes(const std::string& word) {
  std::vector<std::string> notes;
  if (auto a = kUnitAliases.find(word); a != kUnitAliases.end())
    notes.push_back("'" + word + "' is not a unit; did you mean `" + a->second + "`?");
  else
    notes = did_you_mean(word, unit_names());
  std::string list;
  for (const auto& u : unit_names()) list += (list.empty() ? "" : " ") + u;
  notes.push_back("units: " + list + ", combined with * / ^ (`rad/s`, `N*s/m`, `m/s^2`)");
  return notes;
}

std::string number_text(double x, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string dim_text(const spec::Dim& d) {
  if (d == spec::Dim{}) return "no unit";
  // Names people write for the common dimensions.
  static const std::pair<spec::Dim, const char*> named[] = {
      {{1, 1, -2}, "N"},         {{2, 1, -2}, "N*m"},   {{0, 1, -2}, "N/m"},
      {{0, 1, -1}, "N*s/m"},     {{2, 1, -1}, "N*m*s"}, {{2, 1, 0}, "kg*m^2"},
      {{0, 0, -1}, "1/s"},       {{1, 0, -1}, "m/s"},   {{1, 0, -2}, "m/s^2"},
      {{2, 1, -3}, "W"},
  };
  for (const auto& [dim, text] : named)
    if (dim == d) return text;
  std::string num, den;
  auto add = [](std::string& s, const char* u, int e) {
    if (e == 0) return;
    if (!s.empty()) s += "*";
    s += u;
    if (e > 1) s += "^" + std::to_string(e);
  };
  std::pair<const char*, int> parts[] = {{"kg", d.kg}, {"m", d.m}, {"s", d.s}};
  for (auto& [u, e] : parts) {
    if (e > 0) add(num, u, e);
    if (e < 0) add(den, u, -e);
  }
  if (num.empty()) num = "1";
  return den.empty() ? num : num + "/" + den;
}

}  // namespace sp::dsl
