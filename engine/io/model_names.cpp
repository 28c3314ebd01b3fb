#include "engine/io/model_names.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/base/error.h"
#include "engine/base/json_access.h"
#include "engine/base/json_file.h"

namespace loci {

bool ModelNames::positional(const FactorGraph& g) {
  for (VarId v = 0; v < g.numVariables(); ++v) {
    const Variable& var = g.variable(v);
    if (var.name() != std::to_string(v)) return false;
    for (std::size_t s = 0; s < var.card(); ++s)
      if (var.states()[s] != std::to_string(s)) return false;
  }
  return true;
}

void ModelNames::write(const std::string& modelPath, const FactorGraph& g) {
  const std::string path = sidecarPath(modelPath);
  if (positional(g)) {
    std::error_code ec;
    std::filesystem::remove(path, ec);  // a stale sidecar would rename the new file's variables
    return;
  }
  std::ofstream out(path);
  if (!out) throw Error("cannot write the names sidecar " + path);
  // One variable a line: readable, and diffable when a model changes.
  out << "{\"format\": \"loci-names/1\",\n \"variables\": [";
  for (VarId v = 0; v < g.numVariables(); ++v) {
    const nlohmann::ordered_json j = {{"name", g.variable(v).name()}, {"states", g.variable(v).states()}};
    out << (v ? ",\n  " : "\n  ") << j.dump();
  }
  out << "\n]}\n";
  if (!out) throw Error("writing the names sidecar " + path + " failed");
}

FactorGraph ModelNames::apply(const std::string& modelPath, FactorGraph g) {
  const std::string path = sidecarPath(modelPath);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return g;
  const nlohmann::json j = readJsonFile(path, "names sidecar");
  try {
    const json_access::Node root(j);
    root.allowKeys({"format", "variables"});
    const auto format = root["format"];
    if (format.string() != "loci-names/1") format.fail("expected \"loci-names/1\"");
    const auto vars = root["variables"].elements(g.numVariables());
    FactorGraph out;
    for (VarId v = 0; v < g.numVariables(); ++v) {
      vars[v].allowKeys({"name", "states"});
      const auto nameNode = vars[v]["name"];
      const std::string name = nameNode.string();
      if (out.find(name)) nameNode.fail("variable name '" + name + "' is given twice");
      const auto statesNode = vars[v]["states"];
      std::vector<std::string> states;
      std::set<std::string> seen;
      for (const auto& s : statesNode.elements(g.variable(v).card())) {
        states.push_back(s.string());
        if (!seen.insert(states.back()).second) s.fail("state '" + states.back() + "' is given twice");
      }
      out.addVariable(Variable(name, std::move(states)));
    }
    for (const Factor& f : g.factors()) out.addFactor(f);
    return out;
  } catch (const DataError& err) {
    throw err.inFile(path);
  }
}

}  // namespace loci
