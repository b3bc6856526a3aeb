#pragma once
// A one-line progress display for long runs: "LABEL  42%  elapsed 3.1 s  remaining 4.3 s",
// redrawn in place at most every 0.1 s, on stdout only when stdout is a terminal and the
// command is not --quiet or --json (cli-and-formats.md: quiet otherwise).

#include <chrono>
#include <iosfwd>
#include <string>

namespace fourws::cli {

class ProgressLine {
 public:
  /// Draws on `out` only when `enabled`.
  ProgressLine(std::string label, bool enabled, std::ostream& out);
  /// Draws on std::cout when stdout is a terminal and !quiet.
  ProgressLine(std::string label, bool quiet);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// `fraction` in [0, 1] (clamped; NaN shows as 0). Redraws when 0.1 s have passed since the
  /// last drawing, or at 1. `detail` (e.g. the current case) follows the figures.
  void update(double fraction, const std::string& detail = "");
  /// Erases the line (also done by the destructor); later updates draw again.
  void clear();
  bool enabled() const { return enabled_; }

  /// The text of one drawing: the remaining time is elapsed * (1 - f) / f, shown from f >= 1 %.
  static std::string format(const std::string& label, double fraction, double elapsed_s,
                            const std::string& detail = "");
  /// "4.2 s" below a minute, "3 min 07 s" above.
  static std::string formatSeconds(double s);

 private:
  std::string label_;
  bool enabled_;
  std::ostream& out_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
  std::size_t width_ = 0;
};

}  // namespace fourws::cli
