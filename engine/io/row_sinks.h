// Row sinks of a streaming recorder (engine/io/recorder.h): signals.csv, and signals.h5
// when the build has HDF5 (STYLEPHASE_HAVE_HDF5).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/io/recorder.h"

namespace sp::io {

/// signals.csv at `path`, written from the start (header first) or, with `resume_bytes` > 0,
/// continued after its first `resume_bytes` bytes (the rest is cut off). nullptr and *error.
std::unique_ptr<RowSink> open_csv_sink(const std::string& path, const std::vector<Recorder::Column>& columns,
                                       std::string* error, long resume_bytes = 0);


#ifdef STYLEPHASE_HAVE_HDF5
/// signals.h5 at `path` (docs/long-runs.md): a dataset `t` (rows) and one 2-D dataset per signal
/// group (the text before the first '.' of a column's name: its columns x rows), chunked by
/// `chunk_rows` rows, shuffled and deflated; attributes `columns` and `units` name each column.
/// The file (HDF5 1.10 format, written in SWMR mode) holds no time stamps, so the same rows
/// give the same bytes.
std::unique_ptr<RowSink> open_hdf5_sink(const std::string& path, const std::vector<Recorder::Column>& columns,
                                        const std::vector<std::string>& units, size_t chunk_rows, std::string* error);
#endif

/// The rows of a signals.h5 that can be read now (it is written in SWMR mode: also while the run
/// goes on, and after a kill -9) and the time of the last; false when the file cannot be read
/// (absent, damaged, a build without HDF5).
bool hdf5_extent(const std::string& path, long* rows, double* last_t);

}  // namespace sp::io
