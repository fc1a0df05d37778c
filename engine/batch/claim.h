// Claims on sweep points, so that processes sharing a sweep directory (-j, several
// `--point` runs, job-array tasks) never run the same point twice. A claim is an open-file-
// description lock (fcntl F_OFD_SETLK) on DIR/<point>/.claim: the kernel drops it when the
// holder exits in any way (kill -9 included), so a killed process never leaves a point
// claimed. The file holds the holder's description (host, pid, Slurm task) for `status`.
// Over NFS the lock goes through the NFS lock manager (as a POSIX lock).
#pragma once

#include <string>

namespace sp::batch {

class Claim {
 public:
  Claim() = default;
  Claim(const Claim&) = delete;
  Claim& operator=(const Claim&) = delete;
  Claim(Claim&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Claim& operator=(Claim&& o) noexcept;
  ~Claim() { release(); }

  /// Tries to claim `path` (created if needed). True on success. False when another process
  /// holds it (*holder: its description) or on an I/O error (*error set, *holder empty).
  bool take(const std::string& path, const std::string& who, std::string* holder, std::string* error);
  bool held() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  void release();

 private:
  int fd_ = -1;
};

/// Whether `path` is claimed by a live process now (its description in *holder).
bool claimed_by_other(const std::string& path, std::string* holder);

/// This process's description: "host:pid" plus " (Slurm job J_T)" inside an array task.
std::string claimant_text();

}  // namespace sp::batch
