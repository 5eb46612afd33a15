// tests/cli/cli_test_util.h — runs the `bspcsg` binary and captures exit code, stdout, stderr.
#pragma once
#include <sys/wait.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "io/io_test_util.h"

namespace bspcsg::testing {

struct RunResult {
  int exitCode = -1;
  std::string out, err;
};

inline std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

// Runs BSPCSG_EXE with `args`; stdout and stderr go through files in `dir`.
inline RunResult RunBspcsg(const TempDir& dir, const std::vector<std::string>& args) {
  std::string cmd = ShellQuote(BSPCSG_EXE);
  for (const auto& a : args) {  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on " " + s
    cmd += ' ';
    cmd += ShellQuote(a);
  }
  std::string outPath = dir.path() + "/../" + "stdout-" + std::to_string(::getpid());
  std::string errPath = outPath + ".err";
  cmd.append(" >").append(ShellQuote(outPath)).append(" 2>").append(ShellQuote(errPath));
  cmd.append(" </dev/null");
  int status = std::system(cmd.c_str());
  RunResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadText(outPath);
  r.err = ReadText(errPath);
  std::remove(outPath.c_str());
  std::remove(errPath.c_str());
  return r;
}

}  // namespace bspcsg::testing
