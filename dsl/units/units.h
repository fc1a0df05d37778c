// Units of the scene language: names, their SI factor and dimension, and unit products.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dsl/spec/value.h"

namespace sp::dsl {

/// A unit (or product of units) as an SI factor and a dimension.
struct Unit {
  double factor = 1.0;
  spec::Dim dim;
};

/// The unit called `name` (m, cm, mm, km, kg, g, s, ms, us, min, Hz, kHz, rad, deg, N, kN, W, J).
std::optional<Unit> find_unit(const std::string& name);
/// Every unit name, for suggestions.
std::vector<std::string> unit_names();
/// Whether `word` is a common name for a unit that the language spells differently (sec, Hz...).
bool is_unit_alias(const std::string& word);
/// Notes for a word that is not a unit: the unit meant (`sec` -> `s`) or the nearest units,
/// then the list of known units.
std::vector<std::string> unit_notes(const std::string& word);
/// A number for messages and manifests, with `digits` significant digits ("%.*g").
std::string number_text(double x, int digits = 6);
/// Human-readable dimension, e.g. "kg*m^2/s^2" or "1" for dimensionless.
std::string dim_text(const spec::Dim& d);

}  // namespace sp::dsl
