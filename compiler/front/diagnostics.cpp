// front/diagnostics.cpp — formatting and collecting diagnostics.
#include "front/diagnostics.h"

#include <algorithm>
#include <iostream>

namespace bspcsg::front {

const char* SeverityName(Severity s) {
  switch (s) {
    case Severity::kError:
      return "error";
    case Severity::kWarning:
      return "warning";
    case Severity::kNote:
      return "note";
  }
  return "error";
}

Diagnostics::Diagnostics(const SourceManager* sources) : sources_(sources), out_(&std::cerr) {}

std::string Diagnostics::FormatHeader(const Diagnostic& d) const {
  std::string s;
  if (sources_ && d.loc.file != kNoFile && d.loc.file < sources_->FileCount()) {
    s += sources_->Name(d.loc.file);
    if (d.loc.line != 0) {
      s += ':' + std::to_string(d.loc.line) + ':' + std::to_string(d.loc.col);
    }
    s += ": ";
  }
  s += SeverityName(d.severity);
  s += ": ";
  s += d.message;
  return s;
}

namespace {
// Source lines longer than this are shown as a window around the column (generated or minified
// files can have megabyte-long lines).
constexpr size_t kMaxShownLineBytes = 160;
constexpr size_t kShownContextBytes = 70;  // bytes kept on each side of the column

bool IsContinuationByte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// The excerpt as shown: control bytes (binary garbage: NUL, ESC sequences that would reach the
// terminal) and bytes that are not part of valid UTF-8 become '?', one byte for one byte, so
// columns stay where they were; tabs are kept for the caret line.
std::string Printable(std::string_view line) {
  std::string out(line);
  for (size_t i = 0; i < out.size();) {
    const auto c = static_cast<unsigned char>(out[i]);
    size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    bool ok = n > 0 && i + n <= out.size() && (c >= 0x20 || c == '\t') && c != 0x7f;
    for (size_t k = 1; ok && k < n; ++k) ok = IsContinuationByte(out[i + k]);
    if (!ok) n = 1, out[i] = '?';
    i += n;
  }
  return out;
}
}  // namespace

std::string Diagnostics::Format(const Diagnostic& d) const {
  std::string s = FormatHeader(d);
  s += '\n';
  if (!showSource_ || !sources_ || !d.loc.Valid() || d.loc.file >= sources_->FileCount()) {
    return s;
  }
  std::string_view line = sources_->LineText(d.loc);
  if (line.empty() && d.loc.col > 1) return s;
  size_t col = d.loc.col - 1;  // 0-based byte offset of the caret
  std::string prefix, suffix;
  if (line.size() > kMaxShownLineBytes) {
    size_t begin = col > kShownContextBytes ? col - kShownContextBytes : 0;
    size_t end = std::min(line.size(), col + kShownContextBytes);
    while (begin > 0 && begin < line.size() && IsContinuationByte(line[begin])) --begin;
    while (end < line.size() && IsContinuationByte(line[end])) ++end;
    if (begin > 0) prefix = "...";
    if (end < line.size()) suffix = "...";
    line = line.substr(begin, end - begin);
    col -= std::min(col, begin);
  }
  const std::string shown = Printable(line);
  line = shown;
  s += prefix;
  s += line;
  s += suffix;
  s += '\n';
  // Caret under byte column `col`: tabs copied so the caret lines up, UTF-8 continuation bytes
  // skipped so a multi-byte character takes one column on screen.
  s.append(prefix.size(), ' ');
  for (size_t i = 0; i < col && i < line.size(); ++i) {
    if (line[i] == '\t') {
      s += '\t';
    } else if (!IsContinuationByte(line[i])) {
      s += ' ';
    }
  }
  s += "^\n";
  return s;
}

void Diagnostics::Report(Severity severity, SourceLoc loc, std::string message) {
  std::lock_guard<std::mutex> lock(mutex_);
  all_.push_back(Diagnostic{severity, loc, std::move(message)});
  if (severity == Severity::kError) ++errors_;
  if (severity == Severity::kWarning) ++warnings_;
  if (!quiet_ && out_) {
    *out_ << Format(all_.back());
    out_->flush();
  }
}

std::string Diagnostics::FormatAll() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string s;
  for (const Diagnostic& d : all_) s += Format(d);
  return s;
}

void Diagnostics::Clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  all_.clear();
  errors_ = warnings_ = 0;
}

}  // namespace bspcsg::front
