#pragma once
// A progress line for long work (docs/architecture.md, "Layout"): rewritten in place on stderr when stderr
// is a terminal, silent when it is piped or redirected.

#include <string>

namespace mmc::cli {

class ProgressLine {
 public:
  ProgressLine();
  /// Ends the line, so what follows starts on a fresh one.
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  /// Replaces the line with `text` (nothing when disabled).
  void show(const std::string& text);

 private:
  bool enabled_;
  bool shown_ = false;
};

/// "0m07s", "3m20s", "1h05m": durations for progress lines and summaries.
std::string duration_text(double seconds);

}  // namespace mmc::cli
