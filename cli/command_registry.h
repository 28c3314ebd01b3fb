// Subcommands register themselves: each cli/command_*.cpp holds one static
// CommandRegistrar, so adding a command needs no edit of main.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

namespace loci::cli {

using CommandSetup = std::function<void(CLI::App& app)>;

inline std::vector<CommandSetup>& commandSetups() {
  static std::vector<CommandSetup> setups;
  return setups;
}

struct CommandRegistrar {
  explicit CommandRegistrar(CommandSetup setup) { commandSetups().push_back(std::move(setup)); }
};

}  // namespace loci::cli
