// A small reader for numeric CSV files (demonstrations, recorded runs): a header row of
// names, then rows of numbers. Reused by the learner and the estimators.
// Units may be stated per column in the header ("r_knee[deg]" or "r_knee (deg)") or for the
// whole file in a comment line before the header ("# units: deg"); lines starting with '#'
// are comments. Cells "nan"/"NaN"/empty read as NaN, so that callers can report them by
// column and row; any other non-number is an error naming file:line:col.
#pragma once

#include <string>
#include <vector>

namespace sp::pattern {

/// A numeric table read from a CSV file.
struct CsvTable {
  std::string path;                          ///< the file, as given (for messages)
  std::vector<std::string> names;            ///< column names, units stripped
  std::vector<std::string> units;            ///< per column: the unit stated for it, or ""
  std::string file_units;                    ///< unit of a "# units: X" comment, or ""
  std::vector<std::vector<double>> columns;  ///< columns[i][row]
  std::vector<int> lines;                    ///< 1-based file line of every data row

  /// Number of data rows.
  int rows() const { return columns.empty() ? 0 : static_cast<int>(columns[0].size()); }
  /// Index of a column by name, -1 if absent.
  int find(const std::string& name) const;
  /// The unit of column i: its own, else the file's, else "".
  std::string unit_of(int i) const;
};

/// Parses CSV text; `path` only names the source in messages. False + *error on failure.
bool parse_csv(const std::string& text, const std::string& path, CsvTable* out,
               std::string* error);

/// Reads and parses a CSV file. False + *error ("path: cannot open ...") on failure.
bool read_csv(const std::string& path, CsvTable* out, std::string* error);

}  // namespace sp::pattern
