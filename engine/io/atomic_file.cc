#include "engine/io/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

namespace sp::io {
namespace {

// Temporary files being written, for the signal handler to remove. A fixed table of plain
// char buffers, so the handler only reads memory and calls unlink (async-signal-safe).
constexpr int kSlots = 64;
constexpr size_t kPathMax = 4096;
struct Slot {
  std::atomic<int> state{0};   // 0 free, 1 being filled, 2 live
  char path[kPathMax];
};
Slot g_slots[kSlots];
constexpr int kSignals[] = {SIGTERM, SIGINT, SIGHUP};
struct sigaction g_previous[3];
bool g_installed[3] = {false, false, false};

extern "C" void remove_temporaries_and_reraise(int sig) {
  for (auto& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path);
  for (int i = 0; i < 3; ++i)
    if (kSignals[i] == sig && g_installed[i]) ::sigaction(sig, &g_previous[i], nullptr);
  ::raise(sig);
}

// Installs the handler for the signals whose disposition is still the default: a program
// that handles a signal itself (a graceful stop, say) keeps its handler.
void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int i = 0; i < 3; ++i) {
      struct sigaction old {};
      if (::sigaction(kSignals[i], nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
      struct sigaction sa {};
      sa.sa_handler = remove_temporaries_and_reraise;
      sigemptyset(&sa.sa_mask);
      sa.sa_flags = 0;
      g_previous[i] = old;
      g_installed[i] = true;
      ::sigaction(kSignals[i], &sa, nullptr);
    }
  });
}

// Registers a temporary file for removal on a signal; -1 when the table is full or the
// path too long (the file is then only removed on ordinary failures).
int track(const std::string& tmp) {
  install_handlers();
  if (tmp.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (g_slots[i].state.compare_exchange_strong(expected, 1)) {
      std::memcpy(g_slots[i].path, tmp.c_str(), tmp.size() + 1);
      g_slots[i].state.store(2, std::memory_order_release);
      return i;
    }
  }
  return -1;
}

void untrack(int slot) {
  if (slot >= 0) g_slots[slot].state.store(0, std::memory_order_release);
}

}  // namespace

bool write_file_atomic(const std::string& path, const std::function<bool(std::FILE*)>& write,
                       std::string* error) {
  // A temporary name of our own (process and counter), so concurrent writers never share one.
  static std::atomic<unsigned> counter{0};
  const unsigned n = counter++;
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + (n ? "." + std::to_string(n) : "");
  const int slot = track(tmp);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    untrack(slot);
    *error = "cannot create '" + tmp + "': " + std::strerror(errno);
    return false;
  }
  const std::string before = *error;
  errno = 0;
  bool ok = write(f);
  const int write_errno = errno;
  ok = (std::fflush(f) == 0) && ok;
  ok = (::fsync(::fileno(f)) == 0) && ok;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    if (*error == before)
      *error = "cannot write '" + tmp + "': " + std::strerror(write_errno ? write_errno : errno);
    std::remove(tmp.c_str());
    untrack(slot);
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    *error = "cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno);
    std::remove(tmp.c_str());
    untrack(slot);
    return false;
  }
  untrack(slot);
  return true;
}

bool write_file_atomic(const std::string& path, const std::string& content, std::string* error) {
  return write_file_atomic(
      path, [&](std::FILE* f) { return std::fwrite(content.data(), 1, content.size(), f) == content.size(); },
      error);
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

std::string input_named_by(const std::string& output, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  for (const auto& p : inputs) {
    if (same_file(output, p)) return p;
    std::error_code ec;
    if (!fs::is_directory(p, ec)) continue;
    for (const auto& e : fs::directory_iterator(p, ec))
      if (e.is_regular_file(ec) && same_file(output, e.path().string())) return e.path().string();
  }
  return "";
}

bool make_dirs(const std::string& dir, std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create directory '" + dir + "': " + ec.message();
    return false;
  }
  return true;
}

bool read_file(const std::string& path, std::string* content, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = "cannot open '" + path + "': " + std::strerror(errno);
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    *error = "cannot read '" + path + "'";
    return false;
  }
  *content = ss.str();
  return true;
}

}  // namespace sp::io
