// fourws-bench-tracking: time per control step of the optimizing tracker in the closed loop
// (simulator time excluded), per solver, and the derivative evaluations of the step program.
//   fourws-bench-tracking --benchmark_min_time=0.05
#include <malloc.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <vector>
#include <cmath>
#include <memory>

#include "fourws/eval/closed_loop.hpp"
#include "fourws/eval/suite_paths.hpp"
#include "step_problem.hpp"

using namespace fourws;
using namespace fourws::tracking;
using namespace fourws::eval;

namespace {

// One tracker on one suite path in the default simulator; each iteration times one step()
// (restarting the run when it ends).
void trackerStep(benchmark::State& state, TrackerKind kind, const char* path,
                 const TrackerConfig& config = TrackerConfig{}) {
  std::vector<Pose2> poses;
  for (const auto& sp : analyticSuite(1, 1))
    if (sp.name == path) poses = sp.poses;
  const auto ref = ReferenceTrajectory::fromPath(poses, config);
  std::unique_ptr<Tracker> tracker;
  std::unique_ptr<sim::Simulator> simulator;
  long k = 0;
  auto restart = [&] {
    tracker = makeTracker(kind, config, ref);
    simulator = std::make_unique<sim::Simulator>(config.geometry, sim::ActuatorModel::defaults(),
                                                 sim::SimulatorOptions{}, poses.front());
    k = 0;
  };
  restart();
  TrackerOutput out;
  long iterations = 0, steps = 0, fallbacks = 0;
  std::vector<double> seconds;
  for (auto _ : state) {
    state.PauseTiming();
    const TrackerInput in =
        eval::measuredInput(simulator->state(), static_cast<double>(k) * config.dt);
    state.ResumeTiming();
    const TrackerStatus r = tracker->step(in, out);
    state.PauseTiming();
    iterations += out.iterations;
    ++steps;
    if (out.solver_ran) seconds.push_back(out.step_seconds);
    fallbacks += r == TrackerStatus::FallbackShifted || r == TrackerStatus::FallbackGeometric;
    simulator->step(out.commands, config.dt);
    ++k;
    if (r == TrackerStatus::Finished) restart();
    state.ResumeTiming();
  }
  state.counters["iterations_per_step"] =
      static_cast<double>(iterations) / static_cast<double>(std::max(1L, steps));
  std::sort(seconds.begin(), seconds.end());
  auto pct = [&](double q) {
    return seconds.empty() ? 0.0 : seconds[static_cast<std::size_t>(q * static_cast<double>(seconds.size() - 1))];
  };
  state.counters["solver_steps"] = static_cast<double>(seconds.size());
  state.counters["p50_us"] = pct(0.5) * 1e6;
  state.counters["p99_us"] = pct(0.99) * 1e6;
  state.counters["fallbacks"] = static_cast<double>(fallbacks);
}

// The receding horizon against its steps N (uncapped CPU time: the solve as it is), on the
// circle from its start: `fourws-bench-tracking --benchmark_filter=Horizon`.
TrackerConfig horizonConfig(int steps) {
  TrackerConfig c;
  c.solver.horizon_steps = c.solver.nlopt_horizon_steps = steps;
  c.solver.max_cpu_time = 30.0;
  return c;
}
void BM_IpoptHorizonStep(benchmark::State& s) {
  trackerStep(s, TrackerKind::Ipopt, "circle_1m", horizonConfig(static_cast<int>(s.range(0))));
}
void BM_NloptHorizonStep(benchmark::State& s) {
  trackerStep(s, TrackerKind::Nlopt, "circle_1m", horizonConfig(static_cast<int>(s.range(0))));
}
// N = 11 (1.02 s) is the horizon bench track compares (--horizon-steps 0,11).
BENCHMARK(BM_IpoptHorizonStep)->Arg(5)->Arg(10)->Arg(11)->Arg(25)->Arg(50)->Iterations(300)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NloptHorizonStep)->Arg(5)->Arg(10)->Arg(11)->Iterations(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NloptHorizonStep)->Arg(25)->Arg(50)->Iterations(40)->Unit(benchmark::kMicrosecond);

// NLopt's alternative to the dense receding horizon: the short (condensed) program stretched
// to about 1 s, 3 steps of 0.02, 0.5 and 0.5 s (docs/metrics.md).
TrackerConfig stretchedConfig() {
  TrackerConfig c;
  c.solver.horizon = 3;
  c.solver.horizon_step = 0.5;
  c.solver.max_cpu_time = 30.0;
  return c;
}
void BM_NloptStretchedStep_Circle(benchmark::State& s) {
  trackerStep(s, TrackerKind::Nlopt, "circle_1m", stretchedConfig());
}
void BM_NloptStretchedStep_SCurve(benchmark::State& s) {
  trackerStep(s, TrackerKind::Nlopt, "s_curve_heading", stretchedConfig());
}
BENCHMARK(BM_NloptStretchedStep_Circle)->Iterations(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NloptStretchedStep_SCurve)->Iterations(300)->Unit(benchmark::kMicrosecond);

void BM_IpoptStep_Circle(benchmark::State& s) { trackerStep(s, TrackerKind::Ipopt, "circle_1m"); }
void BM_NloptStep_Circle(benchmark::State& s) { trackerStep(s, TrackerKind::Nlopt, "circle_1m"); }
void BM_IpoptStep_SCurve(benchmark::State& s) { trackerStep(s, TrackerKind::Ipopt, "s_curve_heading"); }
void BM_NloptStep_SCurve(benchmark::State& s) { trackerStep(s, TrackerKind::Nlopt, "s_curve_heading"); }
BENCHMARK(BM_IpoptStep_Circle)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NloptStep_Circle)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IpoptStep_SCurve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NloptStep_SCurve)->Unit(benchmark::kMicrosecond);

detail::StepProblemData problemData(int horizon) {
  const RobotGeometry g = RobotGeometry::paper();
  detail::StepProblemData d;
  d.horizon = horizon;
  d.p = g.p();
  for (int i = 0; i < kWheels; ++i) d.wheel[static_cast<std::size_t>(i)] = g.wheel(i);
  d.mu_g = 0.6 * 9.81;
  d.branch = {1, 1, 1, 1};
  for (int k = 0; k < horizon; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    d.step_dt[kk] = k == 0 ? 0.02 : 0.1;
    d.dv_max[kk] = 0.03;
    d.plane[kk] = {1, 0, 0};
    for (std::size_t i = 0; i < kWheels; ++i) {
      d.cone_lo[kk][i] = {std::cos(-0.1), std::sin(-0.1)};
      d.cone_hi[kk][i] = {std::cos(0.1), std::sin(0.1)};
    }
    d.target[kk].x = 0.1 * k;
  }
  return d;
}

void BM_Derivatives(benchmark::State& state) {
  const detail::StepProblem p(problemData(static_cast<int>(state.range(0))));
  std::array<double, 16> x{}, g{};
  std::array<double, 16 * 17 / 2> h{};
  std::array<double, 84 * 8> jac{};
  std::array<double, 84> lambda{};
  lambda.fill(0.1);
  for (int k = 0; k < p.data().horizon; ++k) {
    x[static_cast<std::size_t>(4 * k)] = 1.0;
    x[static_cast<std::size_t>(4 * k + 3)] = 0.5;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.objective(x.data()));
    p.gradient(x.data(), g.data());
    p.jacobianValues(x.data(), jac.data());
    p.hessianValues(x.data(), 1.0, lambda.data(), h.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Derivatives)->DenseRange(1, 4)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  // As the command-line tools do (track_run.hpp): keep freed memory, Ipopt allocates per solve.
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
