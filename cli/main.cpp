// The loci command-line tool. Subcommands live in cli/command_*.cpp and register
// themselves (command_registry.h); each runs its work in its callback.
//
// Exit status (docs/cli.md): 0 success; 2 a usage error, printed as "loci: error: ...":
// what CLI11 rejects (an unknown subcommand or flag, a missing or malformed argument),
// a command-line value the input does not have (a --query or --evidence variable or
// state, ...), and a missing or unreadable input file named on the command line
// (cli/readable_file.h); 1 a model or data error (loci::Error: the content of an input,
// or a file named inside one); 3 an internal error. With --json the error is one JSON
// object on stderr instead (cli/error_report.h).
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "cli/command_registry.h"
#include "cli/error_report.h"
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
  const bool json = loci::cli::ErrorReport::jsonRequested(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
    std::string help = "loci";
    for (const CLI::App* sub = app.get_subcommands().empty() ? nullptr : app.get_subcommands().front(); sub;
         sub = sub->get_subcommands().empty() ? nullptr : sub->get_subcommands().front())
      help += " " + sub->get_name();
    // CLI11 reports a misspelt subcommand (or a flag before any) as a missing subcommand;
    // name what was given.
    const auto extra = app.remaining();
    std::string what = e.what();
    if (app.get_subcommands().empty() && !extra.empty())
      what = (extra.front().rfind('-', 0) == 0 ? "unknown option '" : "unknown subcommand '") + extra.front() + "'";
    const auto report = loci::cli::ErrorReport::usage(what, help + " --help");
    report.print(std::cerr, json);
    return report.exitCode();
  } catch (...) {
    const auto report = loci::cli::ErrorReport::of(std::current_exception());
    report.print(std::cerr, json);
    return report.exitCode();
  }
  return 0;
}
