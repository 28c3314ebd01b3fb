#include "learn/learned_parameters.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>

#include "dsl/semantic/parameter_path.h"
#include "engine/base/error.h"

namespace loci::learn {

namespace {

// The values as a tree of maps, keyed by the parts of their paths.
struct Tree {
  std::optional<double> value;
  std::map<std::string, std::unique_ptr<Tree>> children;
};

void insert(Tree& root, const std::string& path, double value) {
  const auto parts = dsl::splitParameterPath(path);
  if (parts.empty()) throw InvalidArgument("learned parameters: empty path");
  if (parts.front() == "provenance") throw InvalidArgument("learned parameters: path '" + path + "' is under the reserved key 'provenance'");
  Tree* t = &root;
  for (const auto& p : parts) {
    if (t->value) throw InvalidArgument("learned parameters: path '" + path + "' runs through a value");
    auto& c = t->children[p];
    if (!c) c = std::make_unique<Tree>();
    t = c.get();
  }
  if (!t->children.empty()) throw InvalidArgument("learned parameters: path '" + path + "' is a prefix of another");
  t->value = value;
}

void emit(YAML::Emitter& out, const Tree& t) {
  if (t.value) {
    out << *t.value;
    return;
  }
  out << YAML::BeginMap;
  for (const auto& [k, c] : t.children) {
    out << YAML::Key << k << YAML::Value;
    emit(out, *c);
  }
  out << YAML::EndMap;
}

void emitProvenance(YAML::Emitter& out, const LearnResult& r, const LearnedParametersSource& s) {
  out << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "source" << YAML::Value << "learned";
  out << YAML::Key << "data" << YAML::Value << s.data;
  out << YAML::Key << "models" << YAML::Value << YAML::Flow << s.models;
  out << YAML::Key << "initial" << YAML::Value << YAML::Flow << s.initial;
  out << YAML::Key << "method" << YAML::Value << toString(r.method);
  out << YAML::Key << "records" << YAML::Value << r.records;
  out << YAML::Key << "incomplete_records" << YAML::Value << r.incompleteRecords;
  out << YAML::Key << (r.method == LearnMethod::PseudoLikelihood ? "pseudo_log_likelihood" : "log_likelihood") << YAML::Value
      << r.logLikelihood;
  out << YAML::Key << "stop" << YAML::Value << toString(r.stop) + " (" + r.message + ")";
  out << YAML::Key << "standard_errors" << YAML::Value << (r.standardErrorMethod.empty() ? "not computed" : r.standardErrorMethod);
  out << YAML::Key << "values" << YAML::Value << YAML::BeginMap;
  for (const LearnedValue& v : r.values)
    for (const auto& p : v.paths) {
      out << YAML::Key << p << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "status" << YAML::Value << toString(v.status);
      if (v.standardError) out << YAML::Key << "standard_error" << YAML::Value << *v.standardError;
      if (v.atBound) out << YAML::Key << "at_bound" << YAML::Value << true;
      if (v.paths.size() > 1) out << YAML::Key << "tied" << YAML::Value << v.paths.size();
      out << YAML::EndMap;
    }
  out << YAML::EndMap << YAML::EndMap;
}

}  // namespace

void writeLearnedParameters(std::ostream& os, const LearnResult& result, const LearnedParametersSource& source) {
  Tree root;
  for (const LearnedValue& v : result.values)
    for (const auto& p : v.paths) insert(root, p, v.value);
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << YAML::Comment("Learned by loci learn (docs/learning.md): a parameter layer, each value at its param path.");
  out << YAML::BeginMap;
  for (const auto& [k, c] : root.children) {
    out << YAML::Key << k << YAML::Value;
    emit(out, *c);
  }
  emitProvenance(out, result, source);
  out << YAML::EndMap;
  os << out.c_str() << "\n";
}

void writeLearnedParametersFile(const std::string& path, const LearnResult& result, const LearnedParametersSource& source) {
  std::ostringstream text;
  writeLearnedParameters(text, result, source);
  std::ofstream f(path);
  if (!f) throw InvalidArgument("cannot write '" + path + "'");
  f << text.str();
  if (!f) throw InvalidArgument("could not write all of '" + path + "'");
}

}  // namespace loci::learn
