// The real-data evaluation of the estimators (docs/estimation-results.md): leave-subjects-
// out on the running data set (learn the model on half of the runners, estimate on the
// others, then swap), per trial and speed, on spliced 2.5 -> 3.5 -> 4.5 m/s sequences of one
// runner, and from several starting phases. Produced by `stylephase estimate --table`.
#pragma once

#include <string>
#include <vector>

#include "controllers/estimation/recorded_estimation.h"

namespace sp::estimation {

struct TableOptions {
  std::string data_dir;                 ///< folder of RBDS*_run*.csv files
  std::vector<std::string> columns;     ///< model channels; empty: the 13 joint-angle columns
  std::string event = "r_hs";           ///< phase-0 event and truth
  double predict = 0.1;                 ///< prediction horizon [s]
  int start_offsets = 6;                ///< starting phases tried per trial (crop the start)
  int styles = 0;                       ///< J of the learned models; 0: by the 98 % energy rule
  int max_subjects = 0;                 ///< > 0: use only the first N subjects (tests)
  RecordedOptions base;                 ///< estimator parameters (method is set per column)
};

/// One evaluated sequence and method.
struct TableRow {
  std::string trial;        ///< file stem, or "RBDSnnn_splice"
  std::string subject;
  double speed = 0.0;       ///< m/s; 0 for a splice
  Method method = Method::Em;
  RecordedAccuracy acc;
  double worst_converge = 0.0;   ///< largest time to < 10 % over the starting phases [s]
};

/// Runs everything; progress lines go to `log` if not null. False + *error on data errors.
bool run_leave_out_table(const TableOptions& opt, std::vector<TableRow>* rows, std::string* error,
                         void (*log)(const std::string&) = nullptr);

/// The markdown report: summary per speed and method, goals, every row.
std::string format_table(const TableOptions& opt, const std::vector<TableRow>& rows,
                         const std::string& command);

}  // namespace sp::estimation
