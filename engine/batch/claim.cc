#include "engine/batch/claim.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace sp::batch {
namespace {

std::string read_all(int fd) {
  std::string s;
  char buf[512];
  ssize_t n;
  off_t off = 0;
  while ((n = pread(fd, buf, sizeof buf, off)) > 0) {
    s.append(buf, static_cast<size_t>(n));
    off += n;
  }
  while (!s.empty() && (s.back() == '\n' || s.back() == '\0')) s.pop_back();
  return s.empty() ? "another process" : s;
}

}  // namespace

Claim& Claim::operator=(Claim&& o) noexcept {
  if (this != &o) {
    release();
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

bool Claim::take(const std::string& path, const std::string& who, std::string* holder, std::string* error) {
  release();
  holder->clear();
  int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    *error = "cannot open " + path + ": " + std::strerror(errno);
    return false;
  }
  struct flock fl {};
  fl.l_type = F_WRLCK;
  fl.l_whence = SEEK_SET;
  if (::fcntl(fd, F_OFD_SETLK, &fl) != 0) {
    const int e = errno;
    if (e == EAGAIN || e == EACCES) {
      *holder = read_all(fd);
    } else {
      *error = "cannot lock " + path + ": " + std::strerror(e);
    }
    ::close(fd);
    return false;
  }
  const std::string line = who + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, line.data(), line.size(), 0) != static_cast<ssize_t>(line.size())) {
    *error = "cannot write " + path + ": " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  fd_ = fd;
  return true;
}

void Claim::release() {
  if (fd_ >= 0) ::close(fd_);  // closing the description drops its lock
  fd_ = -1;
}

bool claimed_by_other(const std::string& path, std::string* holder) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct flock fl {};
  fl.l_type = F_RDLCK;
  fl.l_whence = SEEK_SET;
  bool held = ::fcntl(fd, F_OFD_GETLK, &fl) == 0 && fl.l_type != F_UNLCK;
  if (held) *holder = read_all(fd);
  ::close(fd);
  return held;
}

std::string claimant_text() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  std::string s = std::string(host) + ":" + std::to_string(::getpid());
  const char* job = std::getenv("SLURM_ARRAY_JOB_ID");
  const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
  if (job && task) s += " (Slurm job " + std::string(job) + "_" + task + ")";
  else if (const char* j = std::getenv("SLURM_JOB_ID")) s += " (Slurm job " + std::string(j) + ")";
  return s;
}

}  // namespace sp::batch
