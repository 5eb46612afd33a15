// front/diagnostics.cpp — formatting and collecting diagnostics.
#include "front/diagnostics.h"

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

std::string Diagnostics::Format(const Diagnostic& d) const {
  std::string s = FormatHeader(d);
  s += '\n';
  if (!showSource_ || !sources_ || !d.loc.Valid() || d.loc.file >= sources_->FileCount()) {
    return s;
  }
  std::string_view line = sources_->LineText(d.loc);
  if (line.empty() && d.loc.col > 1) return s;
  s += line;
  s += '\n';
  // Caret under byte column `col`: tabs copied so the caret lines up, UTF-8 continuation bytes
  // skipped so a multi-byte character takes one column on screen.
  for (uint32_t i = 0; i + 1 < d.loc.col && i < line.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(line[i]);
    if (c == '\t') {
      s += '\t';
    } else if ((c & 0xC0) != 0x80) {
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
