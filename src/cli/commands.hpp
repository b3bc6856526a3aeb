#pragma once
// Registration of the fourws subcommands. Each add*Command registers one subcommand on `app`;
// when it runs, it stores its exit status (cli-and-formats.md: 0 ok, 1 the job failed, 2 usage
// or input error) in `exit_code`.

#include <CLI/CLI.hpp>

namespace fourws::cli {

void addManeuverCommand(CLI::App& app, int& exit_code);
void addDemoCommand(CLI::App& app, int& exit_code);
// The simulator's commands (fourws::sim): `simulate`, `zp` (Table 2), `figures` (Figs. 4-9).
void addSimulateCommand(CLI::App& app, int& exit_code);
void addZpCommand(CLI::App& app, int& exit_code);
void addFiguresCommand(CLI::App& app, int& exit_code);
void addSimulatorCommands(CLI::App& app, int& exit_code);  // all three

// `robot mjcf`: the MuJoCo model generated from a robot file.
void addRobotCommand(CLI::App& app, int& exit_code);

// `fourws bench SUITE`: each suite registers itself on the `bench` parent command.
// (declarations are added here by the library that provides the suite)

// Planning (fourws::planning): `plan`, and `bench plan` on the bench parent.
void addPlanCommand(CLI::App& app, int& exit_code);
void addBenchPlanCommand(CLI::App& bench, int& exit_code);
void addPlanningCommands(CLI::App& app, CLI::App& bench, int& exit_code);  // both

// Tracking (fourws::tracking): `track`, and `bench track` on the bench parent.
void addTrackCommand(CLI::App& app, int& exit_code);
void addBenchTrackCommand(CLI::App& bench, int& exit_code);
void addTrackingCommands(CLI::App& app, CLI::App& bench, int& exit_code);  // both

// `replay`: a recorded path in, wheel commands and predicted motion out (docs/replay.md).
void addReplayCommand(CLI::App& app, int& exit_code);

// `bench soak`: a tracker stepped 10^6 times against random references and states (soak.hpp).
void addBenchSoakCommand(CLI::App& bench, int& exit_code);
// `bench faults`: injected faults, their detection and the stop (bench_faults_command.cpp).
void addBenchFaultsCommand(CLI::App& bench, int& exit_code);

}  // namespace fourws::cli
