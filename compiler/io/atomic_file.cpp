// io/atomic_file.cpp — temporary file beside the destination, fsync, rename; cleanup on failure.
#include "atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>

namespace bspcsg::io {
namespace {

// Creating the temporary file retries on name collisions; 100 random names colliding means
// something else is wrong (e.g. a directory full of our leftovers), so give up then.
constexpr int kMaxCreateAttempts = 100;

std::string Errno() { return std::strerror(errno); }

// Ctrl-C (or a kill) while writing must not leave the temporary behind either: while a write is
// in progress, SIGINT/SIGTERM/SIGHUP unlink it (unlink is async-signal-safe) and then take their
// previous action. Only one write at a time is guarded (the program writes its outputs in turn).
constexpr int kGuardedSignals[] = {SIGINT, SIGTERM, SIGHUP};
char gTempPath[4096];
volatile sig_atomic_t gTempActive = 0;
struct sigaction gPrevious[3];

void OnSignal(int sig) {
  if (gTempActive) ::unlink(gTempPath);
  gTempActive = 0;
  for (int i = 0; i < 3; ++i)
    if (kGuardedSignals[i] == sig) ::sigaction(sig, &gPrevious[i], nullptr);
  ::raise(sig);
}

class SignalGuard {
 public:
  explicit SignalGuard(const std::string& tmpPath) {
    if (gTempActive || tmpPath.size() >= sizeof gTempPath) return;  // nested or too long: skip
    std::memcpy(gTempPath, tmpPath.c_str(), tmpPath.size() + 1);
    struct sigaction sa = {};
    sa.sa_handler = OnSignal;
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < 3; ++i) {
      ::sigaction(kGuardedSignals[i], &sa, &gPrevious[i]);
      if (gPrevious[i].sa_handler == SIG_IGN)  // an ignored signal stays ignored
        ::sigaction(kGuardedSignals[i], &gPrevious[i], nullptr);
    }
    gTempActive = 1;
    armed_ = true;
  }
  ~SignalGuard() {
    if (!armed_) return;
    gTempActive = 0;
    for (int i = 0; i < 3; ++i) ::sigaction(kGuardedSignals[i], &gPrevious[i], nullptr);
  }

 private:
  bool armed_ = false;
};

// Splits "dir/name.ext" into "dir/" (possibly empty), "name" and ".ext" (possibly empty).
void SplitPath(const std::string& path, std::string* dir, std::string* stem, std::string* ext) {
  size_t slash = path.find_last_of('/');
  *dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  size_t dot = base.find_last_of('.');
  if (dot == std::string::npos || dot == 0) dot = base.size();
  *stem = base.substr(0, dot);
  *ext = base.substr(dot);
}

// Creates "dir/.stem.tmp-XXXXXXXX.ext" exclusively; keeps the extension for writers that pick
// the format from the file name. Mode 0666 minus umask, like any plainly created output.
bool CreateTemp(const std::string& path, std::string* tmpPath, std::string* err) {
  std::string dir, stem, ext;
  SplitPath(path, &dir, &stem, &ext);
  std::random_device rd;
  std::mt19937_64 rng((uint64_t(rd()) << 32) ^ rd() ^ uint64_t(getpid()));
  for (int attempt = 0; attempt < kMaxCreateAttempts; ++attempt) {
    char tag[17];
    std::snprintf(tag, sizeof tag, "%016llx", static_cast<unsigned long long>(rng()));
    std::string candidate = dir + "." + stem + ".tmp-" + tag + ext;
    int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      *tmpPath = candidate;
      return true;
    }
    if (errno != EEXIST) {
      *err = "cannot create temporary file: " + Errno();
      return false;
    }
  }
  *err = "cannot create temporary file: too many name collisions";
  return false;
}

bool SyncFile(const std::string& path, std::string* err) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    *err = "cannot reopen temporary file: " + Errno();
    return false;
  }
  bool ok = ::fsync(fd) == 0;
  if (!ok) *err = "cannot flush file to disk: " + Errno();
  ::close(fd);
  return ok;
}

// Makes the rename durable; failure here is not an error (some file systems refuse it).
void SyncDirectory(const std::string& path) {
  std::string dir, stem, ext;
  SplitPath(path, &dir, &stem, &ext);
  int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

bool WriteFileAtomically(
    const std::string& path,
    const std::function<bool(const std::string& tmpPath, std::string* err)>& writer,
    std::string* err) {
  std::string tmpPath;
  if (!CreateTemp(path, &tmpPath, err)) return false;
  SignalGuard guard(tmpPath);
  bool ok = false;
  try {
    ok = writer(tmpPath, err);
  } catch (const std::exception& e) {
    *err = std::string("write failed: ") + e.what();
  } catch (...) {
    *err = "write failed";
  }
  if (ok) ok = SyncFile(tmpPath, err);
  if (ok && ::rename(tmpPath.c_str(), path.c_str()) != 0) {
    *err = "cannot replace file: " + Errno();
    ok = false;
  }
  if (!ok) {
    ::unlink(tmpPath.c_str());
    return false;
  }
  SyncDirectory(path);
  return true;
}

bool WriteFileAtomically(const std::string& path, std::string_view bytes, std::string* err) {
  return WriteFileAtomically(
      path,
      [bytes](const std::string& tmpPath, std::string* e) {
        int fd = ::open(tmpPath.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
        if (fd < 0) {
          *e = "cannot open temporary file: " + Errno();
          return false;
        }
        const char* p = bytes.data();
        size_t left = bytes.size();
        while (left > 0) {
          ssize_t n = ::write(fd, p, left);
          if (n < 0 && errno == EINTR) continue;
          if (n <= 0) {
            *e = "write failed: " + Errno();
            ::close(fd);
            return false;
          }
          p += n;
          left -= size_t(n);
        }
        if (::close(fd) != 0) {
          *e = "write failed: " + Errno();
          return false;
        }
        return true;
      },
      err);
}

}  // namespace bspcsg::io
