// `loci convert IN OUT [--to FORMAT] [--from FORMAT] [--json]`: a model file in another
// format (uai, fg, bif, xmlbif; by extension unless named), or its factor graph as
// Graphviz DOT (OUT.dot or --to dot). BIF and XMLBIF need a Bayesian network.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/readable_file.h"
#include "engine/base/error.h"
#include "engine/io/model_file.h"
#include "viz/area_graph_dot.h"
#include "viz/factor_graph_dot.h"

namespace loci::cli {
namespace {

const std::vector<std::string> kFormats{"uai", "fg", "bif", "xmlbif", "dot"};

// The format an option names, or the one of the file's extension; a usage error when neither.
std::string formatOf(const std::string& named, const std::string& path, const char* option) {
  if (!named.empty()) return named;
  if (std::filesystem::path(path).extension() == ".dot") return "dot";
  try {
    return modelFormatName(modelFormatOf(path));
  } catch (const FormatError&) {
    throw CLI::ValidationError(option, "cannot tell the format of '" + path +
                                           "' from its extension (.uai, .fg, .bif, .xmlbif, .xml, .dot); name it with " +
                                           option);
  }
}

struct ConvertCommand {
  std::string in, out, to, from;
  bool json = false;
  IoLimits io;

  void run() const {
    const std::string inFormat = formatOf(from, in, "--from");
    if (inFormat == "dot") throw CLI::ValidationError("--from", "DOT is an output format only");
    const std::string outFormat = formatOf(to, out, "--to");
    const FactorGraph g = readModelFile(in, modelFormatNamed(inFormat), io);
    if (outFormat == "dot") {
      viz::FactorGraphDotParams p;
      p.graphName = std::filesystem::path(in).stem().string();
      viz::writeTextFile(out, viz::factorGraphDot(g, p));
    } else {
      writeModelFile(out, g, modelFormatNamed(outFormat));
    }
    if (json) {
      const nlohmann::ordered_json j = {{"input", in},          {"input_format", inFormat},
                                        {"output", out},        {"output_format", outFormat},
                                        {"variables", g.numVariables()}, {"factors", g.numFactors()}};
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << "wrote " << out << " (" << outFormat << "): " << g.numVariables() << " variables, "
                << g.numFactors() << " factors\n";
    }
  }
};

const CommandRegistrar registrar([](CLI::App& app) {
  auto state = std::make_shared<ConvertCommand>();
  auto* cmd = app.add_subcommand(
      "convert",
      "Convert a model file between formats (uai, fg, bif, xmlbif), or draw its factor graph as Graphviz DOT. "
      "Names are kept (for .uai and .fg in the sidecar OUT.names.json); BIF and XMLBIF need a Bayesian network "
      "(one normalised conditional table per variable, acyclic)");
  cmd->add_option("IN", state->in, "Model file (.uai, .fg, .bif, .xmlbif or .xml)")->required()->check(kReadableFile);
  cmd->add_option("OUT", state->out, "Output file (.uai, .fg, .bif, .xmlbif, .xml or .dot)")->required();
  cmd->add_option("--to", state->to, "Output format, instead of OUT's extension")->check(CLI::IsMember(kFormats));
  cmd->add_option("--from", state->from, "Input format, instead of IN's extension")
      ->check(CLI::IsMember(std::vector<std::string>(kFormats.begin(), kFormats.end() - 1)));
  cmd->add_flag("--json", state->json, "Print what was written as JSON");
  cmd->add_option("--max-model-bytes", state->io.maxFileBytes, "Largest model file read, in bytes")
      ->capture_default_str();
  cmd->add_option("--max-model-memory", state->io.maxMemoryBytes,
                  "Memory the model read may take (tables and state names), in bytes")
      ->capture_default_str();
  cmd->callback([state] { state->run(); });
});

}  // namespace
}  // namespace loci::cli
