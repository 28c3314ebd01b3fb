// Reading and writing a model file by its extension (or a named format), and reading
// evidence, for the CLI and the bindings (docs/formats.md):
//   .uai            UAI (MARKOV or BAYES), variables named "0", "1", ...
//   .fg             libDAI factor graph, variables named by their labels
//   .bif            BIF Bayesian network, names kept
//   .xmlbif, .xml   XMLBIF 0.3 Bayesian network, names kept
// For .uai and .fg, a names sidecar (MODEL.names.json, engine/io/model_names.h) keeps
// the names: written when the graph has names, applied on reading when present.
// Evidence: .evid (UAI evidence, variables by index) or .json ({"name": state}, where a
// state is its index or its name).
#pragma once

#include <string>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/io/io_limits.h"

namespace loci {

enum class ModelFormat { Uai, Fg, Bif, XmlBif };

// Throws FormatError for an unknown extension.
ModelFormat modelFormatOf(const std::string& path);
// "uai", "fg", "bif", "xmlbif" (InvalidArgument otherwise), and back.
ModelFormat modelFormatNamed(const std::string& name);
std::string modelFormatName(ModelFormat f);

// Throws FormatError for a malformed file.
FactorGraph readModelFile(const std::string& path, const IoLimits& limits = {});
FactorGraph readModelFile(const std::string& path, ModelFormat format, const IoLimits& limits = {});
// BIF and XMLBIF refuse a graph that is not a Bayesian network (InvalidArgument).
void writeModelFile(const std::string& path, const FactorGraph& g);
void writeModelFile(const std::string& path, const FactorGraph& g, ModelFormat format);
Evidence readEvidenceFile(const std::string& path, const FactorGraph& g, const IoLimits& limits = {});

}  // namespace loci
