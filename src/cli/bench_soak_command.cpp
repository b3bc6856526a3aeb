// `fourws bench soak`: the tracker stepped many times (default 10^6) against random references
// and perturbed states; every command checked for limit violations and NaN, and the heap for
// growth (soak.hpp). Exit 1 when any check fails.
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "actuator_preset.hpp"
#include "cli_parse.hpp"
#include "commands.hpp"
#include "plant_options.hpp"
#include "progress_line.hpp"
#include "fourws/eval/soak.hpp"
#include "track_run.hpp"

namespace fourws::cli {
using eval::runSoak;
using eval::SoakOptions;
using eval::SoakResult;

namespace {

struct SoakArgs {
  long steps = 1000000;
  std::string tracker = "nlopt", robot;
  std::uint64_t seed = 1;
  double max_heap_growth_mib = 4.0;
  bool json = false, quiet = false;
  PlantArgs plant{"kinematic", "ideal"};  // fast, and the perturbations are the soak's own
};

int runSoakCommand(const SoakArgs& a) {
  eval::SoakOptions o;
  o.steps = a.steps;
  o.tracker = tracking::parseTrackerKind(a.tracker);
  o.seed = a.seed;
  o.robot = robotFromOption(a.robot);
  o.plant = plantKindFromArgs(a.plant);
  o.sensors = sensorsFromArgs(a.plant);
  if (!(a.max_heap_growth_mib >= 0.0))
    throw std::invalid_argument("--max-heap-growth: must be >= 0 MiB");
  ProgressLine bar("bench soak", a.quiet || a.json);
  o.on_progress = [&bar](double f) { bar.update(f); };
  eval::SoakResult r;
  try {
    r = eval::runSoak(o);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("bench soak: ") + e.what());
  }
  bar.clear();
  const double growth_mib =
      r.heap_baseline >= 0 ? static_cast<double>(r.heap_last - r.heap_baseline) / 1048576.0 : 0.0;
  const bool heap_ok = growth_mib <= a.max_heap_growth_mib;
  const bool ok = r.clean() && heap_ok;
  if (a.json) {
    nlohmann::json j = {
        {"tracker", a.tracker},
        {"robot", o.robot.name},
        {"plant", a.plant.plant},
        {"sensors", a.plant.sensors},
        {"seed", a.seed},
        {"steps", r.steps},
        {"episodes", r.episodes},
        {"episodes_finished", r.episodes_finished},
        {"violations", r.violations},
        {"violations_by_limit", auditJson(r.audit)["violations"]},
        {"violation_worst_excess", auditJson(r.audit)["worst_excess"]},
        {"non_finite_commands", r.non_finite_commands},
        {"nan_inputs", r.nan_inputs},
        {"invalid_input_results", r.invalid_input_results},
        {"fallbacks", r.fallbacks},
        {"resteers", r.resteers},
        {"limited_steps", r.limited_steps},
        {"solver_steps", r.solver_steps},
        {"clamped_steps", r.clamped_steps},
        {"clamped_converged", r.clamped_converged},
        {"clamped_share", r.clamped_share},
        {"clamp_max_delta_change", r.clamp_max_delta_change},
        {"clamp_max_speed_change", r.clamp_max_speed_change},
        {"max_step_seconds", r.max_step_seconds},
        {"wall_seconds", r.wall_seconds},
        {"heap_bytes", {{"baseline", r.heap_baseline}, {"max", r.heap_max}, {"last", r.heap_last}}},
        {"rss_kb", {{"baseline", r.rss_kb_baseline}, {"last", r.rss_kb_last}}},
        {"heap_growth_mib", growth_mib},
        {"first_problem", r.first_problem},
        {"ok", ok}};
    std::cout << j.dump(2) << "\n";
  } else if (!a.quiet) {
    std::ostringstream os;
    os.precision(4);
    os << "bench soak: " << a.tracker << " on " << o.robot.name << " (" << a.plant.plant
       << " plant, " << a.plant.sensors << " sensors), seed " << a.seed << ": "
       << r.steps << " steps in " << r.episodes << " episodes (" << r.episodes_finished
       << " reached the end), " << r.wall_seconds << " s\n"
       << "limit violations " << r.violations << " (audit: " << auditText(r.audit)
       << "), non-finite commands " << r.non_finite_commands << "\n"
       << "NaN inputs " << r.nan_inputs << ", answered ErrorInvalidInput " << r.invalid_input_results
       << "; fallbacks " << r.fallbacks << ", re-steers " << r.resteers
       << ", steps changed by the limit clamp " << r.limited_steps << "\n"
       << "clamped " << r.clamped_share * 100.0 << " % of " << r.solver_steps
       << " solver steps (" << r.clamped_converged << " converged; max change "
       << r.clamp_max_delta_change << " rad, " << r.clamp_max_speed_change << " m/s)\n"
       << "heap in use after warm-up " << r.heap_baseline << " B, max " << r.heap_max
       << " B, last " << r.heap_last << " B (growth " << growth_mib << " MiB, limit "
       << a.max_heap_growth_mib << "); RSS " << r.rss_kb_baseline << " -> " << r.rss_kb_last
       << " KiB\n"
       << "slowest step " << r.max_step_seconds * 1e3 << " ms\n";
    if (!r.first_problem.empty()) os << "first problem: " << r.first_problem << "\n";
    os << (ok ? "soak clean\n" : "SOAK FAILED\n");
    std::cout << os.str();
  }
  return ok ? kExitOk : kExitFailed;
}

}  // namespace

void addBenchSoakCommand(CLI::App& bench, int& exit_code) {
  CLI::App* sub = bench.add_subcommand(
      "soak",
      "Step a tracker STEPS times against random references (the analytic suite, random "
      "starts) and perturbed measured states (relocalisation jumps, noise, occasional NaN); "
      "check every command against the limits and for NaN, and the heap for growth. Exit 1 "
      "when a check fails.");
  auto a = std::make_shared<SoakArgs>();
  sub->add_option("--steps", a->steps, "tracker steps in all")->capture_default_str();
  sub->add_option("--tracker", a->tracker, "ipopt, nlopt, direct, swerve or ipopt-rbeta")
      ->check(CLI::IsMember({"ipopt", "nlopt", "direct", "swerve", "ipopt-rbeta"}))
      ->capture_default_str();
  sub->add_option("--robot", a->robot, kRobotHelp);
  addPlantOptions(sub, a->plant);
  sub->add_option("--seed", a->seed, "seed of the references, starts and perturbations")
      ->capture_default_str();
  sub->add_option("--max-heap-growth", a->max_heap_growth_mib,
                  "largest heap growth after the warm-up episodes, MiB")
      ->capture_default_str();
  sub->add_flag("--json", a->json, "one JSON document on stdout");
  sub->add_flag("--quiet", a->quiet, "no output (the exit status only)");
  sub->callback([a, &exit_code]() { exit_code = runSoakCommand(*a); });
}

}  // namespace fourws::cli
