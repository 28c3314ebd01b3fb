// The loci command-line tool. Subcommands live in cli/command_*.cpp and register
// themselves (command_registry.h); each runs its work in its callback.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "cli/command_registry.h"
#include "engine/base/error.h"

int main(int argc, char** argv) {
  CLI::App app{"loci: probabilistic inference for spatial knowledge"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "loci 0.1.0");
  for (const auto& setup : loci::cli::commandSetups()) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const loci::Error& e) {
    std::cerr << "loci: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "loci: internal error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
