// The loci command-line tool. Subcommands live in cli/command_*.cpp and register
// themselves (command_registry.h); each runs its work in its callback.
//
// Exit status: 0 success; 1 a model or data error (loci::Error, or one a command has
// already reported); 2 a usage error (what CLI11 rejects: an unknown subcommand or flag, a
// missing or malformed argument), printed as "loci: error: ..."; 3 an internal error.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "cli/command_registry.h"
#include "engine/base/error.h"
#include "engine/base/json_file.h"

int main(int argc, char** argv) {
  CLI::App app{"loci: probabilistic inference for spatial knowledge"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "loci 0.1.0");
  for (const auto& setup : loci::cli::commandSetups()) setup(app);
  // Before the command: every JSON reader takes its byte limit from here (docs/limits.md).
  app.add_option_function<std::size_t>(
         "--max-json-bytes", [](std::size_t n) { loci::setDefaultJsonLimits(loci::JsonLimits{n}); },
         "Largest JSON file any command reads, in bytes (default " +
             std::to_string(loci::JsonLimits{}.maxFileBytes) + "); give it before the command");
  constexpr int kInputError = 1, kUsageError = 2, kInternalError = 3;
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command reported its error itself (cli/model_inputs.cpp)
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
    const auto used = app.get_subcommands();
    const std::string help = used.empty() ? "loci --help" : "loci " + used.front()->get_name() + " --help";
    // CLI11 reports a misspelt subcommand (or a flag before any) as a missing subcommand;
    // name what was given.
    const auto extra = app.remaining();
    std::string what = e.what();
    if (used.empty() && !extra.empty())
      what = (extra.front().rfind('-', 0) == 0 ? "unknown option '" : "unknown subcommand '") + extra.front() + "'";
    std::cerr << "loci: error: " << what << "\n(see '" << help << "')\n";
    return kUsageError;
  } catch (const loci::Error& e) {
    std::cerr << "loci: error: " << e.what() << "\n";
    return kInputError;
  } catch (const std::exception& e) {
    std::cerr << "loci: internal error: " << e.what() << "\n";
    return kInternalError;
  }
  return 0;
}
