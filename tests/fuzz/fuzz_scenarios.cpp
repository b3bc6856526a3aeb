// Fuzz target: the scenarios file reader (maps/scenarios.yaml). It returns scenarios with
// unique names, known maps and finite poses, or throws std::invalid_argument starting with the
// file's name; nothing else.
#include <cmath>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>

#include "fourws/maps/scenarios.hpp"
#include "fuzz_map_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzzScratchFile(".scenarios.yaml", data, size);
  try {
    const auto scenarios = fourws::maps::loadScenarios(file, "/shared-maps");
    std::set<std::string> names;
    for (const auto& s : scenarios) {
      if (!names.insert(s.name).second) std::abort();
      if (s.map_yaml.empty()) std::abort();
      for (const auto* p : {&s.start, &s.goal})
        if (!std::isfinite(p->x) || !std::isfinite(p->y) || !std::isfinite(p->yaw)) std::abort();
    }
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).rfind(file.string(), 0) != 0) std::abort();
  }
  return 0;
}
