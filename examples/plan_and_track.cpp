// Plan and track with the fourws library facade: the README's example as a program.
//   fourws-example-plan-and-track [ROBOT.yaml MAP.yaml]
// Plans the warehouse scenario (maps/scenarios.yaml: warehouse_aisles), drives the path in the simulator, then
// shows the real-robot loop: one tracker step against a pose the caller supplies.
#include <cstdio>
#include <string>

#include <fourws/angles.hpp>
#include <fourws/plan_and_track/plan_and_track.hpp>

int main(int argc, char** argv) {
  const std::string root = FOURWS_SOURCE_DIR;
  const std::string robot = argc > 2 ? argv[1] : root + "/robots/paper.yaml";
  const std::string map = argc > 2 ? argv[2] : root + "/maps/warehouse.yaml";
  try {
    auto pt = fourws::PlanAndTrack::fromFiles(robot, map);

    fourws::PlanAndTrackRequest rq;
    rq.plan.start = {4.0, 3.35, 0.0};  // in the first aisle
    rq.plan.goal = {20.0, 10.95, fourws::kPi};  // in another aisle, turned round
    rq.plan.work = fourws::planning::PlanWork{};  // repeatable: counted work, not the clock,
    rq.plan.time_budget = 10.0;                   // which is then only the guard
    const fourws::PlanAndTrackResult r = pt.planAndSimulate(rq);  // plan (OMPL), time, track
    std::printf("plan: %s, %.2f m%s; run: %s\n", fourws::planning::toString(r.plan.status),
                r.plan.length, r.plan.repeatable ? " (repeatable)" : "", fourws::toString(r.status));
    if (r.reference) {
      const auto& m = r.run.metrics;
      std::printf("tracked in %.2f s (bound %.2f s), cross-track RMS %.1f mm, max %.1f mm, "
                  "%ld limit violations\n",
                  m.completion_time, m.time_bound, m.rms_cross_track * 1e3,
                  m.max_cross_track * 1e3, m.limit_violations);
    }
    if (!r.plan.solved()) return 1;

    // The real-robot loop: the caller measures, the tracker commands.
    auto tracker = pt.tracker(*r.reference);
    fourws::tracking::TrackerInput in;
    in.t = 0.0;
    in.pose = r.plan.path.front();  // measured pose; wheels straight and at rest
    fourws::tracking::TrackerOutput out;
    const auto result = tracker->step(in, out);
    std::printf("first command (%s): delta = %.3f %.3f %.3f %.3f rad, V = %.3f %.3f %.3f %.3f m/s\n",
                fourws::tracking::toString(result), out.commands.delta[0], out.commands.delta[1],
                out.commands.delta[2], out.commands.delta[3], out.commands.V[0],
                out.commands.V[1], out.commands.V[2], out.commands.V[3]);
    return r.ok() ? 0 : 1;
  } catch (const std::invalid_argument& e) {  // a bad robot or map file
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
