// cli/main.cpp — dispatches `bspcsg` to its subcommands, on a thread with a large stack: the
// front end, the evaluator and the fold recurse once per nesting level of the model (a module
// recursing 2000 deep overflowed the main thread's 8 MiB).
#include <pthread.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "commands.h"

namespace {
constexpr size_t kStackBytes = size_t(1) << 30;  // reserved, not committed: pages come on use

int Dispatch(std::vector<std::string> args) {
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

struct Job {
  std::vector<std::string> args;
  int rc = 0;
};

void* RunJob(void* p) {
  Job* job = static_cast<Job*>(p);
  job->rc = Dispatch(std::move(job->args));
  return nullptr;
}
}  // namespace

int main(int argc, char** argv) {
  Job job{std::vector<std::string>(argv + 1, argv + argc)};
  pthread_attr_t attr;
  pthread_t thread;
  if (pthread_attr_init(&attr) == 0 && pthread_attr_setstacksize(&attr, kStackBytes) == 0 &&
      pthread_create(&thread, &attr, RunJob, &job) == 0) {
    pthread_join(thread, nullptr);
    pthread_attr_destroy(&attr);
    return job.rc;
  }
  return Dispatch(std::move(job.args));  // no big thread: run here
}
