// cli/progress.cpp — ProgressBar: when to draw, the line's text, redraw and erase with '\r'.
#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>

namespace bspcsg::cli {

ProgressBar::ProgressBar(bool enabled, Sink sink, Clock clock)
    : enabled_(enabled), sink_(std::move(sink)), clock_(std::move(clock)), start_(clock_()) {}

ProgressBar ProgressBar::OnStream(std::FILE* stream, bool quiet, Clock clock) {
  bool terminal = !quiet && ::isatty(::fileno(stream)) == 1;
  return ProgressBar(
      terminal,
      [stream](std::string_view text) {
        std::fwrite(text.data(), 1, text.size(), stream);
        std::fflush(stream);
      },
      std::move(clock));
}

ProgressBar::Clock ProgressBar::SteadyClock() {
  return [] {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
  };
}

std::string ProgressBar::Line(size_t done, size_t total, double seconds) {
  done = std::min(done, total);
  size_t filled = total ? done * kBarWidth / total : 0;
  // Built piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  std::string line(1, '[');
  line.append(filled, '#').append(kBarWidth - filled, '.').append("] ");
  char tail[64];
  std::snprintf(tail, sizeof tail, "%zu/%zu steps %.1fs", done, total, seconds);
  return line + tail;
}

void ProgressBar::Update(size_t done, size_t total) {
  if (!enabled_) return;
  double now = clock_();
  if (now - start_ <= kShowAfterSeconds) return;
  if (lastDraw_ >= 0 && now - lastDraw_ < kRedrawSeconds) return;
  lastDraw_ = now;
  std::string line = Line(done, total, now - start_);
  // Blanks over the tail of a longer previous line; the screen then holds the wider of the two.
  std::string text(1, '\r');
  text += line;
  if (drawnWidth_ > line.size()) text += std::string(drawnWidth_ - line.size(), ' ');
  drawnWidth_ = std::max(drawnWidth_, line.size());
  sink_(text);
}

void ProgressBar::Finish() {
  if (enabled_ && lastDraw_ >= 0) {
    std::string erase(1, '\r');
    erase.append(drawnWidth_, ' ').push_back('\r');
    sink_(erase);
  }
  enabled_ = false;
}

}  // namespace bspcsg::cli
