// fourws: one binary, one subcommand per job (cli-and-formats.md).
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli_parse.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fourws: plan, track and drive 4WS4WD robots (four steered, driven wheels)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "fourws 0.1.0");
  int exit_code = fourws::cli::kExitOk;

  fourws::cli::addManeuverCommand(app, exit_code);
  fourws::cli::addDemoCommand(app, exit_code);
  fourws::cli::addSimulatorCommands(app, exit_code);
  fourws::cli::addRobotCommand(app, exit_code);

  CLI::App* bench = app.add_subcommand("bench", "benchmark suites (a table on stdout, --json)");
  bench->require_subcommand(1);
  fourws::cli::addZpCommand(*bench, exit_code);  // `bench zp` is the Table 2 reproduction
  fourws::cli::addPlanningCommands(app, *bench, exit_code);
  fourws::cli::addTrackingCommands(app, *bench, exit_code);
  fourws::cli::addReplayCommand(app, exit_code);
  fourws::cli::addBenchSoakCommand(*bench, exit_code);
  fourws::cli::addBenchFaultsCommand(*bench, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message to stderr
    return fourws::cli::kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "fourws: " << e.what() << "\n";
    return fourws::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "fourws: " << e.what() << "\n";
    return fourws::cli::kExitFailed;
  }
  return exit_code;
}
