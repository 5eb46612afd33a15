// cli/progress.h — the progress bar of `bspcsg MODEL`: one line on stderr, redrawn in place with
// '\r' ("[#####...............] 12/40 steps 3.2s"), drawn only on a terminal, only once the work
// has taken more than kShowAfterSeconds (fast builds and CI logs see nothing), erased at the end.
// The clock and the output are injected so tests can drive it with fake times and a string.
#pragma once
#include <cstddef>
#include <cstdio>
#include <functional>
#include <string>
#include <string_view>

namespace bspcsg::cli {

class ProgressBar {
 public:
  using Clock = std::function<double()>;               // seconds, monotonic
  using Sink = std::function<void(std::string_view)>;  // the terminal the text goes to

  // Nothing before this: a build that finishes within a second prints no bar at all.
  static constexpr double kShowAfterSeconds = 1.0;
  // At most ten redraws a second: a slow terminal (ssh) must not be flooded by fast steps.
  static constexpr double kRedrawSeconds = 0.1;
  // Cells between the brackets: the whole line stays well under 80 columns.
  static constexpr int kBarWidth = 20;

  // The work starts now (clock()). Draws on `sink` only when `enabled`.
  ProgressBar(bool enabled, Sink sink, Clock clock);
  // A bar on `stream`, enabled when the stream is a terminal (isatty) and not `quiet`.
  static ProgressBar OnStream(std::FILE* stream, bool quiet, Clock clock = SteadyClock());
  // Seconds of std::chrono::steady_clock.
  static Clock SteadyClock();

  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  ~ProgressBar() { Finish(); }

  bool Enabled() const { return enabled_; }
  // `done` of `total` steps are complete (FoldOptions::progress). Redraws when due.
  void Update(size_t done, size_t total);
  // Erases the bar if it was drawn; later Updates draw nothing. Call before printing anything
  // else to the same terminal.
  void Finish();

  // The text of the bar for these numbers (no '\r'), e.g. "[##........] 1/10 steps 1.5s".
  static std::string Line(size_t done, size_t total, double seconds);

 private:
  bool enabled_;
  Sink sink_;
  Clock clock_;
  double start_;
  double lastDraw_ = -1;   // clock() of the last redraw, < 0: never drawn
  size_t drawnWidth_ = 0;  // characters of the line on screen (to erase or overwrite it)
};

}  // namespace bspcsg::cli
