#include "run_folder.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fourws/eval/run_csv.hpp"

namespace fourws::cli {
namespace {

std::ofstream openForWrite(const std::filesystem::path& file) {
  std::ofstream f(file);
  if (!f) throw std::invalid_argument("cannot write '" + file.string() + "'");
  f.precision(12);
  return f;
}

}  // namespace

void writeRunFolder(const std::filesystem::path& dir, const eval::TrackingRun& run,
                    const nlohmann::json& summary) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::invalid_argument("cannot create '" + dir.string() + "': " + ec.message());
  {
    std::ofstream f = openForWrite(dir / "trajectory.csv");
    eval::writeTrajectoryCsv(f, run);
  }
  {
    std::ofstream f = openForWrite(dir / "commands.csv");
    eval::writeCommandsCsv(f, run);
  }
  {
    std::ofstream f = openForWrite(dir / "measurements.csv");
    eval::writeMeasurementsCsv(f, run);
  }
  std::ofstream f = openForWrite(dir / "summary.json");
  f << summary.dump(2) << "\n";
}

bool runPlotScript(const std::string& script, const std::string& args) {
  const std::string cmd = std::string("\"") + FOURWS_PYTHON + "\" \"" + FOURWS_SOURCE_DIR +
                          "/scripts/" + script + "\" " + args;
  return std::system(cmd.c_str()) == 0;
}

}  // namespace fourws::cli
