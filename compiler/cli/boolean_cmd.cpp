// cli/boolean_cmd.cpp — `bspcsg boolean` and `bspcsg diff` (stub until the I/O layer lands).
#include <cstdio>

#include "commands.h"

namespace bspcsg::cli {
int RunBoolean(const std::vector<std::string>&) {
  std::fprintf(stderr, "bspcsg: error: 'boolean' is not implemented yet\n");
  return 2;
}
int RunDiff(const std::vector<std::string>&) {
  std::fprintf(stderr, "bspcsg: error: 'diff' is not implemented yet\n");
  return 2;
}
}  // namespace bspcsg::cli
