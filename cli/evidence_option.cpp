#include "cli/evidence_option.h"

#include <map>

#include "cli/readable_file.h"
#include "cli/variable_lookup.h"
#include "engine/io/model_file.h"

namespace loci::cli {
namespace {

constexpr const char* kOption = "--evidence";

// VAR=STATE holds '=' with no '/' before it (so a path with '=' in a folder name is a file).
bool isAssignment(const std::string& value) {
  const std::size_t eq = value.find('=');
  return eq != std::string::npos && value.find('/') > eq;
}

// The problem with one --evidence value ("" when it is well formed), at parse time.
std::string malformed(const std::string& value) {
  if (!isAssignment(value)) return ReadableFile::problem(value);
  const std::size_t eq = value.find('=');
  if (eq == 0 || eq + 1 == value.size()) return "'" + value + "': expected VAR=STATE";
  return "";
}

}  // namespace

void EvidenceOption::addTo(CLI::App& cmd) {
  cmd.add_option(kOption, values_,
                 "Evidence: VAR=STATE (a variable by name or id, a state by name or index; repeatable), or a file "
                 "(UAI .evid, or JSON {\"variable\": state}); VAR=STATE overrides the file")
      ->type_name("VAR=STATE|FILE")
      ->allow_extra_args(false)  // one value per --evidence: `--evidence x=1 MODEL` leaves MODEL positional
      ->check(CLI::Validator([](std::string& v) { return malformed(v); }, ""));
}

Evidence EvidenceOption::evidenceFor(const FactorGraph& g, const IoLimits& limits) const {
  std::string file;
  std::map<VarId, std::size_t> clamps;  // from the command line
  for (const std::string& value : values_) {
    if (!isAssignment(value)) {
      if (!file.empty()) throw CLI::ValidationError(kOption, "at most one evidence file ('" + file + "', '" + value + "')");
      file = value;
      continue;
    }
    const std::size_t eq = value.find('=');
    const std::string name = value.substr(0, eq), stateText = value.substr(eq + 1);
    const auto v = findVariable(g, name);
    if (!v) throw CLI::ValidationError(kOption, "the model has no variable named '" + name + "' (nor one of that id)");
    const Variable& var = g.variable(*v);
    const auto s = findState(var, stateText);
    if (!s)
      throw CLI::ValidationError(kOption, "variable '" + var.name() + "' has no state '" + stateText +
                                              "'; its states: " + stateList(var) + " (or their indices 0.." +
                                              std::to_string(var.card() - 1) + ")");
    const auto [at, fresh] = clamps.emplace(*v, *s);
    if (!fresh && at->second != *s)
      throw CLI::ValidationError(kOption, "variable '" + var.name() + "' given two states, '" +
                                              var.states()[at->second] + "' and '" + var.states()[*s] + "'");
  }
  Evidence e;
  if (!file.empty()) {
    const Evidence fromFile = readEvidenceFile(file, g, limits);
    for (const auto& [v, s] : fromFile.hard())
      if (!clamps.count(v)) e.clamp(v, s);
    for (const auto& [v, w] : fromFile.soft())
      if (!clamps.count(v)) e.likelihood(v, w);
  }
  for (const auto& [v, s] : clamps) e.clamp(v, s);
  return e;
}

}  // namespace loci::cli
