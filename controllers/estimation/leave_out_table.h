// The real-data evaluation of the estimators (docs/estimation-results.md): leave-subjects-
// out on the running data set (learn the model on half of the runners, estimate on the
// others, then swap), per trial and speed, on spliced 2.5 -> 3.5 -> 4.5 m/s sequences of one
// runner, and from several starting phases. Produced by `stylephase estimate --table`.
// The EM estimator's noise parameters are chosen per fold from the fold's training runners
// only (nested validation): they are split in two halves and a model is learned on each; the
// model-error correlation time is identified from the residuals of the other half
// (error_model.h), and every setting of a small grid (white or that AR(1) error, r, forget
// time) is scored by the phase RMSE on the other half. The best setting is then used on the
// held-out fold, whose runners never influence the choice.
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
  bool tune = true;                     ///< nested choice of the EM setting (else base.em as given)
};

/// One EM setting of the nested tuning grid (the other parameters are those of base.em).
struct EmSetting {
  double r = 0.0, error_time = 0.0, forget_time = 0.0;
  void apply(EmConfig* cfg) const;
};

/// The grid: error_time in {0 (white, the paper), the identified one} x r x forget_time.
std::vector<EmSetting> tuning_grid(double error_time);

/// What the nested tuning did on one outer fold.
struct FoldTuning {
  int fold = 0;                               ///< 0 or 1: the held-out fold
  std::vector<std::string> half[2];           ///< the training runners, split in two halves
  double error_time = 0.0;                    ///< identified model-error correlation time [s]
  double error_sd = 0.0;                      ///< RMS of that model error [rad]
  std::vector<EmSetting> grid;                ///< the settings tried
  std::vector<double> score;                  ///< per setting: mean inner RMSE [%]
  int chosen = -1;                            ///< index into grid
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

struct TableResult {
  std::vector<TableRow> rows;
  std::vector<FoldTuning> tuning;             ///< empty when not tuned
};

/// Runs everything; progress lines go to `log` if not null. False + *error on data errors.
bool run_leave_out_table(const TableOptions& opt, TableResult* out, std::string* error,
                         void (*log)(const std::string&) = nullptr);

/// The setting with the lowest summed score over the folds, its error_time being the mean of
/// the identified ones (what the library defaults should be); false without tuning.
bool combined_choice(const std::vector<FoldTuning>& tuning, EmSetting* out);

/// The markdown report: summary per speed and method, goals, tuning, every row.
std::string format_table(const TableOptions& opt, const TableResult& result,
                         const std::string& command);

}  // namespace sp::estimation
