#include "progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace fourws::cli {

ProgressLine::ProgressLine(std::string label, bool enabled, std::ostream& out)
    : label_(std::move(label)),
      enabled_(enabled),
      out_(out),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

ProgressLine::ProgressLine(std::string label, bool quiet)
    : ProgressLine(std::move(label), !quiet && isatty(STDOUT_FILENO) != 0, std::cout) {}

ProgressLine::~ProgressLine() { clear(); }

std::string ProgressLine::formatSeconds(double s) {
  char buf[48];
  if (!(s >= 0.0) || !std::isfinite(s)) return "?";
  if (s < 59.95) {
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  } else {
    const long total = std::lround(s);
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", total / 60, total % 60);
  }
  return buf;
}

std::string ProgressLine::format(const std::string& label, double fraction, double elapsed_s,
                                 const std::string& detail) {
  const double f = std::isnan(fraction) ? 0.0 : std::clamp(fraction, 0.0, 1.0);
  std::ostringstream os;
  char pct[16];
  std::snprintf(pct, sizeof pct, "%3d%%", static_cast<int>(std::floor(100.0 * f)));
  os << label << "  " << pct << "  elapsed " << formatSeconds(elapsed_s) << "  remaining "
     << (f >= 0.01 ? formatSeconds(elapsed_s * (1.0 - f) / f) : std::string("?"));
  if (!detail.empty()) os << "  " << detail;
  return os.str();
}

void ProgressLine::update(double fraction, const std::string& detail) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && fraction < 1.0 && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const std::string text =
      format(label_, fraction, std::chrono::duration<double>(now - start_).count(), detail);
  // Pad over a longer previous drawing.
  out_ << '\r' << text << std::string(width_ > text.size() ? width_ - text.size() : 0, ' ')
       << std::flush;
  width_ = std::max(width_, text.size());
  drawn_ = true;
}

void ProgressLine::clear() {
  if (!enabled_ || !drawn_) return;
  out_ << '\r' << std::string(width_, ' ') << '\r' << std::flush;
  drawn_ = false;
  width_ = 0;
}

}  // namespace fourws::cli
