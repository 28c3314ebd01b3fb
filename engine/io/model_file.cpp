#include "engine/io/model_file.h"

#include <nlohmann/json.hpp>

#include "engine/base/error.h"
#include "engine/base/json_access.h"
#include "engine/base/json_file.h"
#include "engine/io/bif_format.h"
#include "engine/io/fg_format.h"
#include "engine/io/model_names.h"
#include "engine/io/uai_format.h"
#include "engine/io/xmlbif_format.h"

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
  if (endsWith(path, ".bif")) return ModelFormat::Bif;
  if (endsWith(path, ".xmlbif") || endsWith(path, ".xml")) return ModelFormat::XmlBif;
  throw FormatError(path, 0, "unknown model format (expected a .uai, .fg, .bif, .xmlbif or .xml file)");
}

ModelFormat modelFormatNamed(const std::string& name) {
  for (ModelFormat f : {ModelFormat::Uai, ModelFormat::Fg, ModelFormat::Bif, ModelFormat::XmlBif})
    if (modelFormatName(f) == name) return f;
  throw InvalidArgument("unknown model format '" + name + "' (expected uai, fg, bif or xmlbif)");
}

std::string modelFormatName(ModelFormat f) {
  switch (f) {
    case ModelFormat::Uai: return "uai";
    case ModelFormat::Fg: return "fg";
    case ModelFormat::Bif: return "bif";
    case ModelFormat::XmlBif: return "xmlbif";
  }
  return "?";
}

FactorGraph readModelFile(const std::string& path, const IoLimits& limits) {
  return readModelFile(path, modelFormatOf(path), limits);
}

FactorGraph readModelFile(const std::string& path, ModelFormat format, const IoLimits& limits) {
  switch (format) {
    case ModelFormat::Uai: return ModelNames::apply(path, UaiFormat::read(path, limits).graph);
    case ModelFormat::Fg: return ModelNames::apply(path, readFgFile(path, limits));
    case ModelFormat::Bif: return BifFormat::read(path, limits);
    case ModelFormat::XmlBif: return XmlBifFormat::read(path, limits);
  }
  throw FormatError(path, 0, "unknown model format");
}

void writeModelFile(const std::string& path, const FactorGraph& g) { writeModelFile(path, g, modelFormatOf(path)); }

void writeModelFile(const std::string& path, const FactorGraph& g, ModelFormat format) {
  switch (format) {
    case ModelFormat::Uai:
      UaiFormat::writeFile(path, g);
      ModelNames::write(path, g);
      return;
    case ModelFormat::Fg:
      writeFgFile(path, g);
      ModelNames::write(path, g);
      return;
    case ModelFormat::Bif: BifFormat::writeFile(path, g); return;
    case ModelFormat::XmlBif: XmlBifFormat::writeFile(path, g); return;
  }
}

Evidence readEvidenceFile(const std::string& path, const FactorGraph& g, const IoLimits& limits) {
  if (endsWith(path, ".json")) return readJsonEvidence(path, g);
  return UaiFormat::readEvidence(path, g, limits);
}

}  // namespace loci
