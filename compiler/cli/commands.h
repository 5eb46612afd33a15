// cli/commands.h — the subcommands of `bspcsg`, one file each. Each returns the exit code:
// 0 ok, 1 model/input error, 2 usage error, 3 (diff only) outside tolerance.
#pragma once
#include <string>
#include <vector>

namespace bspcsg::cli {

int RunBoolean(const std::vector<std::string>& args);  // bspcsg boolean OP A B ... -o OUT
int RunDiff(const std::vector<std::string>& args);     // bspcsg diff A B [--tolerance T]
int RunModel(const std::vector<std::string>& args);    // bspcsg MODEL [-o OUT ...] [options]
int RunBuild(const std::vector<std::string>& args);    // bspcsg build MODEL... --out-dir DIR

}  // namespace bspcsg::cli
