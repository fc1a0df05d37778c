// The steps of `stylephase estimate --model M DATA` after its options are read, shared by the
// command (cli/cmd_estimate.cc) and the Python module: the data read with the model's channels,
// the truth events checked, the estimate, its accuracy against the events.
#pragma once

#include <string>

#include "controllers/estimation/recorded_estimation.h"
#include "controllers/pattern/learned_model.h"
#include "controllers/pattern/sequence.h"

namespace sp::cli {

struct EstimatedData {
  pattern::Sequence seq;
  bool loaded = false;                      ///< seq was read (its warnings are to be printed)
  estimation::RecordedEstimate est;
  estimation::RecordedAccuracy acc;         ///< with a truth column
};

/// `model_name` names the model in the message for a missing channel. False and *error (the
/// CLI's message) on failure; out->loaded says whether the data were read before it.
bool estimate_data(const pattern::LearnedModel& model, const std::string& model_name, const std::string& data,
                   const std::string& units, const std::string& truth, const estimation::RecordedOptions& options,
                   double from, EstimatedData* out, std::string* error);

}  // namespace sp::cli
