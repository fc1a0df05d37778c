#include "controllers/pattern/csv.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace sp::pattern {
namespace {

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

bool all_digits(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// Splits "name[deg]" or "name (deg)" into name and unit. An index such as the "[3]" of the
// recorder's "robot.joints.angle[3]" is part of the name, not a unit.
void split_unit(const std::string& cell, std::string* name, std::string* unit) {
  std::string c = trim(cell);
  unit->clear();
  for (auto [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    size_t o = c.rfind(open);
    if (o != std::string::npos && !c.empty() && c.back() == close &&
        !all_digits(trim(c.substr(o + 1, c.size() - o - 2)))) {
      *unit = trim(c.substr(o + 1, c.size() - o - 2));
      *name = trim(c.substr(0, o));
      return;
    }
  }
  *name = c;
}

// Splits one line at commas, remembering the 1-based column where each cell starts.
void split_cells(const std::string& line, std::vector<std::string>* cells, std::vector<int>* cols) {
  cells->clear();
  cols->clear();
  size_t start = 0;
  while (true) {
    size_t comma = line.find(',', start);
    cells->push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    cols->push_back(static_cast<int>(start) + 1);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

bool parse_number(const std::string& cell, double* v) {
  std::string c = trim(cell);
  if (c.empty() || c == "nan" || c == "NaN" || c == "NAN") {
    *v = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  // Decimal only: strtod would also read "0x1A" as 26.
  if (c.find_first_of("xXpP") != std::string::npos) return false;
  const char* b = c.c_str();
  char* end = nullptr;
  errno = 0;
  *v = std::strtod(b, &end);
  return end == b + c.size() && errno != ERANGE;
}

std::string unquote(const std::string& s) {
  std::string t = trim(s);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') return t.substr(1, t.size() - 2);
  return t;
}

std::string where(const std::string& path, int line, int col) {
  return path + ":" + std::to_string(line) + ":" + std::to_string(col) + ": ";
}

}  // namespace

int CsvTable::find(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

std::string CsvTable::unit_of(int i) const {
  if (i >= 0 && i < static_cast<int>(units.size()) && !units[i].empty()) return units[i];
  return file_units;
}

namespace {

// Lines in a file (a fast pre-pass, so the columns are allocated once at their size instead of
// growing by doubling: a wide, long recording would otherwise briefly need twice its memory).
size_t count_lines(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::vector<char> buf(1 << 20);
  size_t n = 0;
  while (f) {
    f.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    n += static_cast<size_t>(std::count(buf.data(), buf.data() + f.gcount(), '\n'));
  }
  return n + 1;
}

bool parse_stream(std::istream& in, const std::string& path, const std::vector<std::string>& keep,
                  CsvTable* out, std::string* error, size_t rows_hint = 0) {
  *out = CsvTable{};
  out->path = path;
  std::string line;
  int lineno = 0;
  bool have_header = false;
  std::vector<std::string> cells;
  std::vector<int> cols;
  std::vector<char> stored;
  while (std::getline(in, line)) {
    ++lineno;
    std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      std::string body = trim(t.substr(1));
      if (body.rfind("units:", 0) == 0) out->file_units = trim(body.substr(6));
      continue;
    }
    split_cells(line, &cells, &cols);
    if (!have_header) {
      if (cells.size() == 1)
        for (auto [sep, name] : {std::pair{';', "';'"}, std::pair{'\t', "tabs"}})
          if (line.find(sep) != std::string::npos) {
            *error = where(path, lineno, 1) + "the header has no comma but " + name +
                     ": this reader wants comma-separated values (convert the file, e.g. "
                     "tr '" + (sep == ';' ? std::string(";") : std::string("\\t")) + "' ',')";
            return false;
          }
      for (const auto& c : cells) {
        std::string name, unit;
        split_unit(unquote(c), &name, &unit);
        if (name.empty()) {
          *error = where(path, lineno, cols[out->names.size()]) + "empty column name in the header";
          return false;
        }
        if (out->find(name) >= 0) {
          *error = where(path, lineno, cols[out->names.size()]) + "duplicate column '" + name + "'";
          return false;
        }
        out->names.push_back(name);
        out->units.push_back(unit);
        stored.push_back(keep.empty() || stored.empty() ||
                         std::find(keep.begin(), keep.end(), name) != keep.end());
      }
      out->columns.assign(out->names.size(), {});
      for (size_t i = 0; i < stored.size(); ++i)
        if (stored[i]) out->columns[i].reserve(rows_hint);
      out->lines.reserve(rows_hint);
      have_header = true;
      continue;
    }
    if (cells.size() != out->names.size()) {
      *error = where(path, lineno, 1) + "expected " + std::to_string(out->names.size()) +
               " cells, found " + std::to_string(cells.size());
      return false;
    }
    for (size_t i = 0; i < cells.size(); ++i) {
      double v;
      if (!parse_number(cells[i], &v)) {
        *error = where(path, lineno, cols[i]) + "column '" + out->names[i] + "': '" +
                 trim(cells[i]) + "' is not a number";
        return false;
      }
      if (stored[i]) out->columns[i].push_back(v);
    }
    out->lines.push_back(lineno);
  }
  if (in.bad()) {
    *error = path + ": read error after line " + std::to_string(lineno);
    return false;
  }
  if (!have_header) {
    *error = path + ": no header row (the file is empty)";
    return false;
  }
  return true;
}

}  // namespace

bool parse_csv(const std::string& text, const std::string& path, CsvTable* out,
               std::string* error) {
  std::istringstream in(text);
  return parse_stream(in, path, {}, out, error);
}

bool read_csv(const std::string& path, CsvTable* out, std::string* error) {
  return read_csv(path, {}, out, error);
}

bool read_csv(const std::string& path, const std::vector<std::string>& keep, CsvTable* out,
              std::string* error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    *error = path + ": cannot open the file";
    return false;
  }
  return parse_stream(f, path, keep, out, error, count_lines(path));
}

}  // namespace sp::pattern
