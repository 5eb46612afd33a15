// tests/io/atomic_file_test.cpp — WriteFileAtomically: content, replacement, and no leftovers
// (neither the output nor the temporary) when the writer fails or throws.
#include "atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>

#include "io/io_test_util.h"

namespace bspcsg::io {
namespace {

using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

TEST(AtomicFile, WritesBytes) {
  TempDir dir;
  std::string err;
  ASSERT_TRUE(WriteFileAtomically(dir / "a.txt", std::string_view("hello\n"), &err)) << err;
  EXPECT_EQ(ReadText(dir / "a.txt"), "hello\n");
  EXPECT_EQ(dir.List(), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, ReplacesExistingFile) {
  TempDir dir;
  WriteText(dir / "a.txt", "old");
  std::string err;
  ASSERT_TRUE(WriteFileAtomically(dir / "a.txt", std::string_view("new"), &err)) << err;
  EXPECT_EQ(ReadText(dir / "a.txt"), "new");
  EXPECT_EQ(dir.List(), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, TempIsInSameFolderWithSameExtension) {
  TempDir dir;
  std::string seen, err;
  ASSERT_TRUE(WriteFileAtomically(
      dir / "model.glb",
      [&](const std::string& tmp, std::string*) {
        seen = tmp;
        WriteText(tmp, "x");
        return true;
      },
      &err));
  EXPECT_EQ(seen.substr(0, dir.path().size() + 8), dir.path() + "/.model.");
  EXPECT_EQ(seen.substr(seen.size() - 4), ".glb");
  EXPECT_EQ(ReadText(dir / "model.glb"), "x");
}

TEST(AtomicFile, FailingWriterLeavesNothingAndKeepsOldFile) {
  TempDir dir;
  WriteText(dir / "keep.off", "previous");
  std::string err;
  EXPECT_FALSE(WriteFileAtomically(
      dir / "keep.off",
      [](const std::string& tmp, std::string* e) {
        WriteText(tmp, "half");
        *e = "disk on fire";
        return false;
      },
      &err));
  EXPECT_EQ(err, "disk on fire");
  EXPECT_EQ(dir.List(), std::vector<std::string>{"keep.off"});
  EXPECT_EQ(ReadText(dir / "keep.off"), "previous");
}

TEST(AtomicFile, ThrowingWriterLeavesNothing) {
  TempDir dir;
  std::string err;
  EXPECT_FALSE(WriteFileAtomically(
      dir / "x.stl",
      [](const std::string& tmp, std::string*) -> bool {
        WriteText(tmp, "half");
        throw std::runtime_error("boom");
      },
      &err));
  EXPECT_EQ(err, "write failed: boom");
  EXPECT_TRUE(dir.List().empty());
}

TEST(AtomicFile, MissingFolder) {
  TempDir dir;
  std::string err;
  EXPECT_FALSE(WriteFileAtomically(dir / "no/x.stl", std::string_view("x"), &err));
  EXPECT_EQ(err, "cannot create temporary file: No such file or directory");
}

TEST(AtomicFile, DestinationIsAFolder) {
  TempDir dir;
  std::filesystem::create_directory(dir / "out.stl");
  std::string err;
  EXPECT_FALSE(WriteFileAtomically(dir / "out.stl", std::string_view("x"), &err));
  EXPECT_EQ(err, "cannot replace file: Is a directory");
  EXPECT_EQ(dir.List(), std::vector<std::string>{"out.stl"});
}

// A process killed while writing (here: SIGTERM from the writer itself) leaves no temporary.
TEST(AtomicFile, KilledWhileWritingLeavesNothing) {
  TempDir dir;
  pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::string err;
    WriteFileAtomically(
        dir / "out.stl",
        [](const std::string& tmp, std::string*) {
          WriteText(tmp, "half");
          ::raise(SIGTERM);
          return true;
        },
        &err);
    ::_exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_TRUE(dir.List().empty());
}

}  // namespace
}  // namespace bspcsg::io
