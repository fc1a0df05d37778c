// A small reader for numeric CSV files (demonstrations, recorded runs): a header row of
// names, then rows of numbers. Reused by the learner and the estimators.
// Units may be stated per column in the header ("r_knee[deg]" or "r_knee (deg)") or for the
// whole file in a comment line before the header ("# units: deg"); lines starting with '#'
// are comments. Cells "nan"/"NaN"/empty read as NaN, so that callers can report them by
// column and row; any other non-number (hexadecimal "0x1A" included) is an error naming
// file:line:col. Header names may be double-quoted. A header that holds ';' or a tab but no
// comma gets a hint that the reader wants commas.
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
  int rows() const { return static_cast<int>(lines.size()); }
  /// Index of a column by name, -1 if absent.
  int find(const std::string& name) const;
  /// The unit of column i: its own, else the file's, else "".
  std::string unit_of(int i) const;
};

/// Parses CSV text; `path` only names the source in messages. False + *error on failure.
bool parse_csv(const std::string& text, const std::string& path, CsvTable* out,
               std::string* error);

/// Reads and parses a CSV file line by line (the text is never held whole). False + *error
/// ("path: cannot open ...") on failure.
bool read_csv(const std::string& path, CsvTable* out, std::string* error);

/// As read_csv, but stores only the columns named in `keep` (and the first column, time);
/// the other columns are checked for structure only and their vectors stay empty. An
/// empty `keep` stores every column. Saves memory on wide, long recordings.
bool read_csv(const std::string& path, const std::vector<std::string>& keep, CsvTable* out,
              std::string* error);

}  // namespace sp::pattern
