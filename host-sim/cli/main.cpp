// ramo — host CLI: kinematics, learning, QP, manifold, cloud, replay, sim, bench.
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "ramo/config/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ramo — Reactive Approach Motions towards allowable manifolds (host tools and simulator)"};
  app.require_subcommand(1);
  ramo::cli::Runner run;
  for (ramo::cli::CommandFactory f : ramo::cli::commandRegistry()) f(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : ramo::cli::kExitBadInput;
  }
  try {
    return run ? run() : ramo::cli::kExitBadInput;
  } catch (const ramo::config::ConfigError& e) {
    std::cerr << "ramo: " << e.what() << "\n";
    return ramo::cli::kExitBadInput;
  } catch (const std::exception& e) {
    // Anything else thrown out of a command is an input the command could not use (a
    // directory read as a file, a symlink loop, a full disk for an output): exit 2, never 1
    // ("ran, expectation not met") and never an abort.
    std::cerr << "ramo: error: " << e.what() << "\n";
    return ramo::cli::kExitBadInput;
  } catch (...) {
    std::cerr << "ramo: error: unknown exception\n";
    return ramo::cli::kExitBadInput;
  }
}
