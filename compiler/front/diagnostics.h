// front/diagnostics.h — the one diagnostics path of the whole compiler. Every stage (lexer,
// parser, evaluator, geometry, back ends, CLI) reports errors, warnings and notes to a
// Diagnostics sink, which prints them as
//     file:line:col: error: message
//     <the source line>
//         ^
// ("warning:" / "note:" likewise) and counts them.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <mutex>
#include <string>
#include <vector>

#include "front/source.h"

namespace bspcsg::front {

enum class Severity { kError, kWarning, kNote };

struct Diagnostic {
  Severity severity;
  SourceLoc loc;  // loc.Valid() false: printed without position
  std::string message;
};

class Diagnostics {
 public:
  // `sources` (may be null) is used for file names and source lines.
  explicit Diagnostics(const SourceManager* sources = nullptr);

  void SetSources(const SourceManager* sources) { sources_ = sources; }
  // Where diagnostics are printed (default std::cerr). Not owned.
  void SetStream(std::ostream* out) { out_ = out; }
  // Quiet: collect and count, print nothing.
  void SetQuiet(bool quiet) { quiet_ = quiet; }
  bool Quiet() const { return quiet_; }
  // Print the source line + caret under each located diagnostic (default on).
  void SetShowSourceLine(bool show) { showSource_ = show; }

  // Records (and unless quiet prints) one diagnostic. Thread-safe.
  void Report(Severity severity, SourceLoc loc, std::string message);
  void Error(SourceLoc loc, std::string message) {
    Report(Severity::kError, loc, std::move(message));
  }
  void Warning(SourceLoc loc, std::string message) {
    Report(Severity::kWarning, loc, std::move(message));
  }
  void Note(SourceLoc loc, std::string message) {
    Report(Severity::kNote, loc, std::move(message));
  }

  int ErrorCount() const { return errors_; }
  int WarningCount() const { return warnings_; }
  bool HasErrors() const { return errors_ > 0; }
  const std::vector<Diagnostic>& All() const { return all_; }

  // "file:line:col: error: message" (first line only, no source line).
  std::string FormatHeader(const Diagnostic& d) const;
  // The full printed text: header, then source line and caret line when available; ends in '\n'.
  std::string Format(const Diagnostic& d) const;
  // Every collected diagnostic, Format()ted, concatenated (handy in tests).
  std::string FormatAll() const;

  void Clear();

 private:
  const SourceManager* sources_;
  std::ostream* out_;
  bool quiet_ = false;
  bool showSource_ = true;
  int errors_ = 0;
  int warnings_ = 0;
  std::vector<Diagnostic> all_;
  mutable std::mutex mutex_;
};

const char* SeverityName(Severity s);  // "error", "warning", "note"

}  // namespace bspcsg::front
