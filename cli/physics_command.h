// The `loci physics` command group (issue 15): its subcommands live in
// cli/command_physics_*.cpp and add themselves to the one "physics" subcommand.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "physics/body_shape.h"
#include "physics/functional_relation.h"

namespace loci::cli {

// The "physics" subcommand of `app`, created by the first caller.
inline CLI::App* physicsCommand(CLI::App& app) {
  try {
    return app.get_subcommand("physics");
  } catch (const CLI::OptionNotFound&) {
    CLI::App* cmd = app.add_subcommand("physics", "Functional relations learned from physics simulation (docs/physics.md)");
    cmd->require_subcommand(1);
    return cmd;
  }
}

// "FOR", "SUP", ... (case-insensitive) or a typed error naming the option.
inline FunctionalRelation relationOption(const std::string& s, const std::string& option) {
  const auto r = parseFunctionalRelation(s);
  if (!r) throw CLI::ValidationError(option, "unknown relation '" + s + "' (expected FOR, SUP, LOC, PRO or CON)");
  return *r;
}

inline BodyType typeOption(const std::string& s, const std::string& option) {
  const auto t = parseBodyType(s);
  if (!t || *t == BodyType::Table)
    throw CLI::ValidationError(option, "unknown object type '" + s +
                                           "' (expected box, cylinder, sphere, polyhedron, hollow-box or hollow-polyhedron)");
  return *t;
}

}  // namespace loci::cli
