#include "cli/estimate_data.h"

namespace sp::cli {

bool estimate_data(const pattern::LearnedModel& model, const std::string& model_name, const std::string& data,
                   const std::string& units, const std::string& truth, const estimation::RecordedOptions& ro,
                   double from, EstimatedData* out, std::string* err) {
  pattern::SequenceOptions so{model.channel_names(), units, truth};
  if (!pattern::load_sequence(data, so, &out->seq, err)) {
    if (err->find("no column") != std::string::npos) *err += " (a channel of the model " + model_name + ")";
    return false;
  }
  out->loaded = true;
  // Everything the accuracy needs is checked before the output is written.
  if (!truth.empty() && !estimation::check_truth_events(out->seq, err)) return false;
  if (ro.method == estimation::Method::Time && !estimation::check_truth_events(out->seq, err)) {
    *err += "; the time-based estimator needs --truth with at least two events";
    return false;
  }
  if (!estimation::estimate_recorded(model, out->seq, ro, &out->est, err)) return false;
  if (!truth.empty() && !estimation::recorded_accuracy(out->seq, out->est, ro.predict, from, &out->acc, err))
    return false;
  return true;
}

}  // namespace sp::cli
