#include "fourws/io/path_csv.hpp"

#include <fstream>
#include <limits>
#include <stdexcept>

namespace fourws::io {

void writePathCsv(std::ostream& out, const std::vector<Pose2>& path) {
  // Positions to 12 significant digits; yaw exactly (round trip), since a yaw near pi
  // rounded to 12 digits lands above pi and the reader then wraps it, with a warning.
  const auto old_precision = out.precision();
  out << "x,y,yaw\n";
  for (const Pose2& p : path) {
    out.precision(12);
    out << p.x << ',' << p.y << ',';
    out.precision(std::numeric_limits<double>::max_digits10);
    out << p.yaw << '\n';
  }
  out.precision(old_precision);
}

void writePathCsv(const std::filesystem::path& file, const std::vector<Pose2>& path) {
  std::ofstream f(file);
  if (!f) throw std::invalid_argument("cannot write '" + file.string() + "'");
  writePathCsv(f, path);
  if (!f) throw std::invalid_argument("cannot write '" + file.string() + "'");
}

}  // namespace fourws::io
