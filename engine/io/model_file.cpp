#include "engine/io/model_file.h"

#include <nlohmann/json.hpp>

#include "engine/base/error.h"
#include "engine/base/json_access.h"
#include "engine/base/json_file.h"
#include "engine/io/fg_format.h"
#include "engine/io/uai_format.h"

namespace loci {

namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Evidence readJsonEvidence(const std::string& path, const FactorGraph& g) {
  const nlohmann::json j = readJsonFile(path, "evidence file");
  try {
    Evidence e;
    for (const auto& [name, state] : json_access::Node(j).members()) {
      const auto v = g.find(name);
      if (!v) state.fail("no variable named '" + name + "'");
      const Variable& var = g.variable(*v);
      const nlohmann::json& s = state.json();
      if (s.is_number_unsigned() && s.get<std::size_t>() < var.card()) {
        e.clamp(*v, s.get<std::size_t>());
      } else if (s.is_string() && var.stateIndex(s.get<std::string>())) {
        e.clamp(*v, *var.stateIndex(s.get<std::string>()));
      } else {
        state.fail("state " + s.dump() + " is neither a state name nor an index below " + std::to_string(var.card()));
      }
    }
    return e;
  } catch (const DataError& err) {
    throw err.inFile(path);
  }
}
}  // namespace

ModelFormat modelFormatOf(const std::string& path) {
  if (endsWith(path, ".uai")) return ModelFormat::Uai;
  if (endsWith(path, ".fg")) return ModelFormat::Fg;
  throw FormatError(path, 0, "unknown model format (expected a .uai or .fg file)");
}

FactorGraph readModelFile(const std::string& path, const IoLimits& limits) {
  switch (modelFormatOf(path)) {
    case ModelFormat::Uai: return UaiFormat::read(path, limits).graph;
    case ModelFormat::Fg: return readFgFile(path, limits);
  }
  throw FormatError(path, 0, "unknown model format");
}

void writeModelFile(const std::string& path, const FactorGraph& g) {
  switch (modelFormatOf(path)) {
    case ModelFormat::Uai: UaiFormat::writeFile(path, g); return;
    case ModelFormat::Fg: writeFgFile(path, g); return;
  }
}

Evidence readEvidenceFile(const std::string& path, const FactorGraph& g, const IoLimits& limits) {
  if (endsWith(path, ".json")) return readJsonEvidence(path, g);
  return UaiFormat::readEvidence(path, g, limits);
}

}  // namespace loci
