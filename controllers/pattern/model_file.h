// The model file: a versioned, self-describing text file. Line 1 names the format and its
// version, line 2 the payload's length and FNV-1a 64-bit checksum, then the payload: JSON with
// the columns, units, J, energies, hyperparameters, training provenance and the arrays (see
// docs/learning.md). Loading checks all of it and names the file and what is wrong.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "controllers/pattern/learned_model.h"

namespace sp::pattern {

/// The format version this build writes and reads.
inline constexpr int kModelFormatVersion = 1;
/// First word of every model file.
inline constexpr const char* kModelMagic = "stylephase-pattern-model";

/// 64-bit FNV-1a hash of bytes (the model file checksum).
uint64_t fnv1a64(std::string_view bytes);

/// The whole file text of a model.
std::string serialize_model(const LearnedModel& m);

/// Parses file text; `path` names the source in messages. Null + *error on failure.
std::shared_ptr<const LearnedModel> parse_model(const std::string& text, const std::string& path,
                                                std::string* error);

/// Writes the model atomically (temporary file, then rename). False + *error on failure.
bool save_model(const LearnedModel& m, const std::string& path, std::string* error);

/// Loads and validates a model file; on failure returns null and a clear message naming the
/// file and what is wrong (version, truncation, checksum, content).
std::shared_ptr<const LearnedModel> load_model(const std::string& path, std::string* error);

/// As load_model, cached by canonical path (reloaded if the file changed), for nodes that share
/// one model in a scene. Thread-safe.
std::shared_ptr<const LearnedModel> load_model_cached(const std::string& path, std::string* error);

/// Checks that the model's channels are `expected`, in order; message names the model file
/// and the first mismatch.
bool check_model_columns(const ObservationModel& m, const std::vector<std::string>& expected,
                         const std::string& model_path, std::string* error);

}  // namespace sp::pattern
