// signals.h5: the HDF5 row sink (engine/io/row_sinks.h). Built only with HDF5.
#ifdef STYLEPHASE_HAVE_HDF5
#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <map>

#include "engine/io/row_sinks.h"

namespace sp::io {
namespace {

// Writes a 1-D attribute of variable-length UTF-8 strings.
bool string_attribute(hid_t obj, const char* name, const std::vector<std::string>& values) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  hsize_t n = values.size();
  hid_t space = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  bool ok = attr >= 0 && H5Awrite(attr, type, ptrs.data()) >= 0;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  return ok;
}

class Hdf5Sink final : public RowSink {
 public:
  struct Group {
    std::string name;
    std::vector<size_t> cols;   // indices into the recorder's columns
    hid_t dset = -1;
  };

  ~Hdf5Sink() override { close_handles(); }

  bool open(const std::string& path, const std::vector<Recorder::Column>& columns,
            const std::vector<std::string>& units, size_t chunk_rows, std::string* error) {
    path_ = path;
    ncols_ = columns.size();
    // Bounded memory whatever the duration: no chunk cache (every write is of whole chunks, but
    // the last, and goes straight to the file) and a metadata cache of at most 4 MiB (the chunk
    // index grows with the rows).
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_cache(fapl, 0, 0, 0, 1.0);
    H5AC_cache_config_t mdc;
    mdc.version = H5AC__CURR_CACHE_CONFIG_VERSION;
    if (H5Pget_mdc_config(fapl, &mdc) >= 0) {
      mdc.set_initial_size = true;
      mdc.initial_size = 1 << 20;
      mdc.min_size = 1 << 20;
      mdc.max_size = 4 << 20;
      H5Pset_mdc_config(fapl, &mdc);
    }
    // The 1.10 format (extensible-array chunk indexes: with the 1.8 format's B-trees, memory grew
    // with the number of chunks) and SWMR writing (below): readers see every flushed chunk while
    // the run goes on and after a kill -9 (h5py: File(path, "r", swmr=True)).
    H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
    hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    H5Pset_obj_track_times(fcpl, 0);   // the root group's object header: no time stamps either
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
    H5Pclose(fcpl);
    H5Pclose(fapl);
    if (file_ < 0) return fail("create", error);
    std::vector<std::string> names{"t"};
    std::map<std::string, size_t> index;
    for (size_t c = 0; c < columns.size(); ++c) {
      const std::string& n = columns[c].name;
      names.push_back(n);
      const auto dot = n.find('.');
      std::string g = dot == std::string::npos ? "signals" : n.substr(0, dot);
      if (g == "t") g = "t_";
      auto [it, fresh] = index.emplace(g, groups_.size());
      if (fresh) groups_.push_back({g, {}, -1});
      groups_[it->second].cols.push_back(c);
    }
    hid_t root = H5Gopen2(file_, "/", H5P_DEFAULT);
    bool ok = string_attribute(root, "format", {"stylephase-signals/1"}) && string_attribute(root, "columns", names);
    H5Gclose(root);
    if (!ok) return fail("write", error);
    t_ = make_dataset("t", 1, chunk_rows, error);
    if (t_ < 0) return false;
    if (!string_attribute(t_, "units", {"s"})) return fail("write", error);
    for (auto& g : groups_) {
      g.dset = make_dataset(g.name, g.cols.size(), chunk_rows, error);
      if (g.dset < 0) return false;
      std::vector<std::string> cn, cu;
      for (size_t c : g.cols) {
        cn.push_back(columns[c].name);
        cu.push_back(c < units.size() ? units[c] : "");
      }
      if (!string_attribute(g.dset, "columns", cn) || !string_attribute(g.dset, "units", cu)) return fail("write", error);
    }
    if (H5Fstart_swmr_write(file_) < 0) return fail("start SWMR writing", error);
    return flush(error);
  }

  bool write_rows(std::span<const double> times, std::span<const double> data, std::string* error) override {
    const hsize_t n = times.size();
    if (n == 0) return true;
    if (!append(t_, 1, times.data(), n)) return fail("write", error);
    for (auto& g : groups_) {   // column after column: a chunk holds each signal's run of values
      const size_t k = g.cols.size();
      buf_.resize(n * k);
      for (size_t j = 0; j < k; ++j)
        for (size_t r = 0; r < n; ++r) buf_[j * n + r] = data[r * ncols_ + g.cols[j]];
      if (!append(g.dset, k, buf_.data(), n)) return fail("write", error);
    }
    rows_ += n;
    return true;
  }

  bool flush(std::string* error) override {
    if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) return fail("write", error);
    return true;
  }

  bool close(std::string* error) override {
    bool ok = H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0;
    ok = close_handles() && ok;
    if (ok) {   // the data on disk before the manifest says complete
      int fd = ::open(path_.c_str(), O_RDONLY);
      ok = fd >= 0 && ::fsync(fd) == 0;
      if (fd >= 0) ::close(fd);
    }
    if (!ok) return fail("write", error);
    return true;
  }

  std::string file_name() const override {
    auto s = path_.rfind('/');
    return s == std::string::npos ? path_ : path_.substr(s + 1);
  }

 private:
  // `t`: (rows); a group's dataset: (columns, rows), so that each signal's values lie together
  // (they compress better). Chunks of whole flush intervals, at most 1 MiB.
  hid_t make_dataset(const std::string& name, size_t k, size_t chunk_rows, std::string* error) {
    const bool is_t = name == "t";
    const int rank = is_t ? 1 : 2;
    const hsize_t rows = std::clamp<hsize_t>(chunk_rows, 1, std::max<hsize_t>(1, (1u << 20) / (8 * k)));
    hsize_t dims[2] = {is_t ? 0 : k, 0}, maxdims[2] = {is_t ? H5S_UNLIMITED : k, H5S_UNLIMITED};
    hsize_t chunk[2] = {is_t ? rows : k, rows};
    hid_t space = H5Screate_simple(rank, dims, maxdims);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, rank, chunk);
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 4);
    H5Pset_obj_track_times(dcpl, 0);   // no time stamps: the same rows give the same file
    hid_t d = H5Dcreate2(file_, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Pclose(dcpl);
    H5Sclose(space);
    if (d < 0) fail("create a dataset in", error);
    return d;
  }

  bool append(hid_t d, size_t k, const double* values, hsize_t n) {
    const bool is_t = d == t_;
    const int rank = is_t ? 1 : 2;
    hsize_t size[2] = {is_t ? rows_ + n : k, rows_ + n};
    if (H5Dset_extent(d, size) < 0) return false;
    hid_t fs = H5Dget_space(d);
    hsize_t start[2] = {is_t ? rows_ : 0, rows_}, count[2] = {is_t ? n : k, n};
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr);
    hid_t ms = H5Screate_simple(rank, count, nullptr);
    const bool ok = H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, values) >= 0;
    H5Sclose(ms);
    H5Sclose(fs);
    return ok;
  }

  bool close_handles() {
    bool ok = true;
    for (auto& g : groups_)
      if (g.dset >= 0) {
        ok = H5Dclose(g.dset) >= 0 && ok;
        g.dset = -1;
      }
    if (t_ >= 0) ok = H5Dclose(t_) >= 0 && ok;
    t_ = -1;
    if (file_ >= 0) ok = H5Fclose(file_) >= 0 && ok;
    file_ = -1;
    return ok;
  }

  bool fail(const char* what, std::string* error) {
    *error = std::string("cannot ") + what + " '" + path_ + "' (HDF5" + (errno ? std::string(": ") + std::strerror(errno) : "") + ")";
    return false;
  }

  std::string path_;
  size_t ncols_ = 0;
  hid_t file_ = -1, t_ = -1;
  std::vector<Group> groups_;
  std::vector<double> buf_;
  hsize_t rows_ = 0;
};

}  // namespace

std::unique_ptr<RowSink> open_hdf5_sink(const std::string& path, const std::vector<Recorder::Column>& columns,
                                        const std::vector<std::string>& units, size_t chunk_rows, std::string* error) {
  static const bool quiet = [] {
    return H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0;   // errors: ours
  }();
  (void)quiet;
  auto s = std::make_unique<Hdf5Sink>();
  if (!s->open(path, columns, units, chunk_rows, error)) return nullptr;
  return s;
}

bool hdf5_extent(const std::string& path, long* rows, double* last_t) {
  static const bool quiet = [] { return H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0; }();
  (void)quiet;
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
  if (f < 0) return false;
  bool ok = false;
  hid_t d = H5Dopen2(f, "t", H5P_DEFAULT);
  if (d >= 0) {
    hid_t fs = H5Dget_space(d);
    hsize_t n = 0;
    if (H5Sget_simple_extent_ndims(fs) == 1 && H5Sget_simple_extent_dims(fs, &n, nullptr) == 1) {
      *rows = long(n);
      *last_t = 0;
      ok = true;
      if (n > 0) {
        hsize_t start = n - 1, count = 1;
        H5Sselect_hyperslab(fs, H5S_SELECT_SET, &start, nullptr, &count, nullptr);
        hid_t ms = H5Screate_simple(1, &count, nullptr);
        ok = H5Dread(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, last_t) >= 0;
        H5Sclose(ms);
      }
    }
    H5Sclose(fs);
    H5Dclose(d);
  }
  H5Fclose(f);
  return ok;
}

}  // namespace sp::io
#else
#include "engine/io/row_sinks.h"
namespace sp::io {
bool hdf5_extent(const std::string&, long*, double*) { return false; }
}  // namespace sp::io
#endif
