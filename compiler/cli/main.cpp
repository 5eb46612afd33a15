// cli/main.cpp — dispatches `bspcsg` to its subcommands.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "commands.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fprintf(stderr, "usage: bspcsg MODEL -o OUT [options] | bspcsg boolean OP A B ... -o OUT"
                         " | bspcsg diff A B\n(try --help)\n");
    return 2;
  }
  const std::string& first = args[0];
  if (first == "--version") {
    std::printf("bspcsg %s\n", BSPCSG_VERSION);
    return 0;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (first == "boolean") return bspcsg::cli::RunBoolean(rest);
  if (first == "diff") return bspcsg::cli::RunDiff(rest);
  if (first == "build") return bspcsg::cli::RunBuild(rest);
  return bspcsg::cli::RunModel(args);
}
