#include "engine/io/row_sinks.h"

#include <stdio_ext.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace sp::io {
namespace {

class CsvSink final : public RowSink {
 public:
  CsvSink(std::FILE* f, std::string path, size_t columns, long bytes)
      : f_(f), path_(std::move(path)), columns_(columns), bytes_(bytes) {}
  ~CsvSink() override {
    if (f_) std::fclose(f_);
  }
  bool write_rows(std::span<const double> times, std::span<const double> data, std::string* error) override {
    buf_.clear();
    append_csv_rows(buf_, times, data, columns_);
    if (std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size()) return cut_back(error);
    bytes_ += long(buf_.size());
    return true;
  }
  bool flush(std::string* error) override {
    if (std::fflush(f_) != 0) return cut_back(error);
    good_ = bytes_;
    return true;
  }
  bool close(std::string* error) override {
    bool ok = std::fflush(f_) == 0 && ::fsync(::fileno(f_)) == 0;
    const int e = errno;
    ok = std::fclose(f_) == 0 && ok;
    f_ = nullptr;
    if (!ok) {
      errno = e ? e : errno;
      return fail("write", error);
    }
    return true;
  }
  std::string file_name() const override {
    auto s = path_.rfind('/');
    return s == std::string::npos ? path_ : path_.substr(s + 1);
  }
  long bytes() const override { return bytes_; }

 private:
  // A write failed (a full disk): the file is cut back to the rows of the last good flush, so
  // that it ends with a whole row and the space of the failed chunk is free for the manifest.
  bool cut_back(std::string* error) {
    fail("write", error);
    __fpurge(f_);   // what stdio still holds is not written later, past the cut
    if (::ftruncate(::fileno(f_), good_) == 0) bytes_ = good_;
    return false;
  }
  bool fail(const char* what, std::string* error) {
    *error = std::string("cannot ") + what + " '" + path_ + "': " + std::strerror(errno);
    return false;
  }
  std::FILE* f_;
  std::string path_;
  size_t columns_;
  long bytes_;
  long good_ = bytes_;   // bytes of the last successful flush
  std::string buf_;
};

}  // namespace

std::unique_ptr<RowSink> open_csv_sink(const std::string& path, const std::vector<Recorder::Column>& columns,
                                       std::string* error, long resume_bytes) {
  std::FILE* f = std::fopen(path.c_str(), resume_bytes > 0 ? "r+b" : "wb");
  auto fail = [&](const char* what) -> std::unique_ptr<RowSink> {
    *error = std::string("cannot ") + what + " '" + path + "': " + std::strerror(errno);
    if (f) std::fclose(f);
    return nullptr;
  };
  if (!f) return fail(resume_bytes > 0 ? "open" : "create");
  long bytes = 0;
  if (resume_bytes > 0) {
    if (::ftruncate(::fileno(f), resume_bytes) != 0 || std::fseek(f, resume_bytes, SEEK_SET) != 0)
      return fail("truncate");
    bytes = resume_bytes;
  } else {
    const std::string h = csv_header(columns);
    if (std::fwrite(h.data(), 1, h.size(), f) != h.size() || std::fflush(f) != 0) return fail("write");
    bytes = long(h.size());
  }
  return std::make_unique<CsvSink>(f, path, columns.size(), bytes);
}


}  // namespace sp::io
