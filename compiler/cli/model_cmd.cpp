// cli/model_cmd.cpp — `bspcsg MODEL ...` (stub until the front end lands).
#include <cstdio>

#include "commands.h"

namespace bspcsg::cli {
int RunModel(const std::vector<std::string>&) {
  std::fprintf(stderr, "bspcsg: error: compiling models is not implemented yet\n");
  return 2;
}
}  // namespace bspcsg::cli
