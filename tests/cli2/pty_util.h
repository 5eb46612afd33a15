// tests/cli2/pty_util.h — a pseudo-terminal pair: a "real" terminal for the progress bar tests.
#pragma once
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace bspcsg::testing {

// The terminal side of a pseudo-terminal pair; reads what the bar wrote from the master side.
class PseudoTerminal {
 public:
  PseudoTerminal() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) return;
    int slave = ::open(::ptsname(master_), O_RDWR | O_NOCTTY);
    if (slave >= 0) terminal_ = ::fdopen(slave, "w");
  }
  ~PseudoTerminal() {
    if (terminal_) std::fclose(terminal_);
    if (master_ >= 0) ::close(master_);
  }
  std::FILE* terminal() const { return terminal_; }
  // The terminal's device name (for a shell redirect), "" if none.
  std::string Name() const { return terminal_ ? ::ptsname(master_) : ""; }
  // Everything written so far (waits up to 200 ms for the first byte).
  std::string Drain() const {
    std::string out;
    pollfd p{master_, POLLIN, 0};
    while (::poll(&p, 1, out.empty() ? 200 : 20) > 0) {
      char buf[256];
      ssize_t n = ::read(master_, buf, sizeof buf);
      if (n <= 0) break;
      out.append(buf, size_t(n));
    }
    return out;
  }

 private:
  int master_ = -1;
  std::FILE* terminal_ = nullptr;
};

}  // namespace bspcsg::testing
