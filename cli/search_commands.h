// The `loci search` subcommands beyond plan and simulate (cli/command_search.cpp):
// `problem` derives the explicit problem from a map (cli/command_search_problem.cpp),
// `run` runs simulated episodes in a floor plan (cli/command_search_run.cpp). What
// both read: the knowledge, the target, the object prototypes, the perceived scenes and
// the derivation's parameters.
#pragma once

#include <CLI/CLI.hpp>

#include <map>
#include <string>
#include <vector>

#include "kb/default/knowledge_base.h"
#include "search/object_prototypes.h"
#include "search/planner.h"
#include "search/problem_derivation.h"

namespace loci::cli {

struct DeriveOptions {
  std::vector<std::string> kb;      // empty: the shipped default knowledge
  std::string target;
  std::vector<std::string> scenes;  // ROOM=PERCEPTION.json
  std::string objects;              // empty: the shipped prototypes
  ProblemDerivationParams params;
  bool noPlaceholders = false;

  void addOptions(CLI::App& cmd);
  KnowledgeBase knowledge() const;
  ObjectPrototypes prototypes() const;
  // Each --scene read (readPerceivedRooms, cli/map_inputs.h).
  std::vector<PerceivedRoom> perceivedRooms() const;
  ProblemDerivationParams derivationParams() const;
};

// "eq7", "eq8", "eq9", "exhaustive" -> the policy, for --policy.
std::map<std::string, search::Policy> policyNames();

void addSearchProblemCommand(CLI::App& search);
void addSearchRunCommand(CLI::App& search);

}  // namespace loci::cli
