// tests/cli2/cli2_progress_test.cpp — ProgressBar (compiler/cli/progress.h) driven by a fake
// clock: nothing within the first second, a bar redrawn with '\r' after it, rate-limited,
// erased at the end; nothing at all on a stream that is not a terminal (or with -q); a real
// pseudo-terminal enables it.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/progress.h"
#include "cli2/pty_util.h"

namespace bspcsg::cli {

using bspcsg::testing::PseudoTerminal;
namespace {

// A bar on a string, with a clock the test sets.
struct FakeTerminal {
  double now = 100.0;
  std::string text;
  ProgressBar Bar(bool enabled = true) {
    return ProgressBar(
        enabled, [this](std::string_view s) { text += s; }, [this] { return now; });
  }
};

TEST(ProgressBar, LineText) {
  EXPECT_EQ(ProgressBar::Line(12, 40, 3.21), "[######..............] 12/40 steps 3.2s");
  EXPECT_EQ(ProgressBar::Line(0, 0, 1.04), "[....................] 0/0 steps 1.0s");
  EXPECT_EQ(ProgressBar::Line(40, 40, 12.0), "[####################] 40/40 steps 12.0s");
  EXPECT_EQ(ProgressBar::Line(9, 4, 2), "[####################] 4/4 steps 2.0s");  // done clamped
}

TEST(ProgressBar, NothingWithinTheFirstSecond) {
  FakeTerminal t;
  {
    ProgressBar bar = t.Bar();
    bar.Update(1, 10);
    t.now += 0.5;
    bar.Update(5, 10);
    t.now += 0.5;  // exactly 1 s: still nothing ("more than one second")
    bar.Update(10, 10);
    bar.Finish();
  }
  EXPECT_EQ(t.text, "");
}

TEST(ProgressBar, DrawnAfterOneSecondThenErased) {
  FakeTerminal t;
  ProgressBar bar = t.Bar();
  t.now += 0.7;
  bar.Update(1, 40);
  EXPECT_EQ(t.text, "");
  t.now += 0.5;  // 1.2 s
  bar.Update(12, 40);
  EXPECT_EQ(t.text, "\r[######..............] 12/40 steps 1.2s");
  t.now += 2.0;  // 3.2 s
  bar.Update(20, 40);
  EXPECT_EQ(t.text,
            "\r[######..............] 12/40 steps 1.2s"
            "\r[##########..........] 20/40 steps 3.2s");
  t.text.clear();
  bar.Finish();
  EXPECT_EQ(t.text, "\r" + std::string(39, ' ') + "\r");
  t.text.clear();
  t.now += 5;
  bar.Update(30, 40);  // after Finish: nothing, and no second erase
  bar.Finish();
  EXPECT_EQ(t.text, "");
}

TEST(ProgressBar, RedrawsAtMostTenTimesASecond) {
  FakeTerminal t;  // times in binary fractions: exact in double
  ProgressBar bar = t.Bar();
  t.now += 1.25;
  bar.Update(1, 9);
  size_t first = t.text.size();
  ASSERT_GT(first, 0u);
  t.now += 0.0625;
  bar.Update(2, 9);  // 62.5 ms after the last draw: skipped
  EXPECT_EQ(t.text.size(), first);
  t.now += 0.03125;
  bar.Update(3, 9);  // 93.75 ms: skipped
  EXPECT_EQ(t.text.size(), first);
  t.now += 0.0625;
  bar.Update(4, 9);  // 156.25 ms: drawn
  EXPECT_EQ(t.text.substr(first), "\r[########............] 4/9 steps 1.4s");
}

TEST(ProgressBar, ShorterLineBlanksTheOldTail) {
  FakeTerminal t;
  ProgressBar bar = t.Bar();
  t.now += 2;
  bar.Update(100, 1000);  // "[##..] 100/1000 steps 2.0s": 42 characters
  t.text.clear();
  t.now += 1;
  bar.Update(5, 9);  // the total shrank (a new plan): 37 characters + 5 blanks
  EXPECT_EQ(t.text, "\r[###########.........] 5/9 steps 3.0s     ");
  t.text.clear();
  bar.Finish();  // erases the widest line that was on screen
  EXPECT_EQ(t.text, "\r" + std::string(42, ' ') + "\r");
}

TEST(ProgressBar, DisabledDrawsNothing) {
  FakeTerminal t;
  {
    ProgressBar bar = t.Bar(false);
    t.now += 5;
    bar.Update(3, 4);
  }  // the destructor finishes
  EXPECT_EQ(t.text, "");
}

TEST(ProgressBar, DestructorErasesADrawnBar) {
  FakeTerminal t;
  {
    ProgressBar bar = t.Bar();
    t.now += 1.25;
    bar.Update(0, 3);
  }
  std::string line = "[....................] 0/3 steps 1.2s";
  EXPECT_EQ(t.text, "\r" + line + "\r" + std::string(line.size(), ' ') + "\r");
}

// A regular file (as stderr redirected in CI) is not a terminal: nothing is ever written.
TEST(ProgressBar, NothingOnAStreamThatIsNotATerminal) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  double now = 0;
  {
    ProgressBar bar = ProgressBar::OnStream(file, false, [&] { return now; });
    EXPECT_FALSE(bar.Enabled());
    now = 10;
    bar.Update(1, 2);
  }
  EXPECT_EQ(std::ftell(file), 0L);
  std::fclose(file);
}

TEST(ProgressBar, DrawsOnARealTerminalUnlessQuiet) {
  PseudoTerminal pty;
  if (!pty.terminal()) GTEST_SKIP() << "no pseudo-terminal available";
  double now = 0;
  {
    ProgressBar quiet = ProgressBar::OnStream(pty.terminal(), true, [&] { return now; });
    EXPECT_FALSE(quiet.Enabled());
    now = 3;
    quiet.Update(1, 2);
  }
  now = 0;
  ProgressBar bar = ProgressBar::OnStream(pty.terminal(), false, [&] { return now; });
  EXPECT_TRUE(bar.Enabled());
  now = 0.9;
  bar.Update(1, 2);
  now = 2.5;
  bar.Update(1, 2);
  bar.Finish();
  std::string line = "[##########..........] 1/2 steps 2.5s";
  EXPECT_EQ(pty.Drain(), "\r" + line + "\r" + std::string(line.size(), ' ') + "\r");
}

}  // namespace
}  // namespace bspcsg::cli
