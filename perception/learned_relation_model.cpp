#include "perception/learned_relation_model.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "engine/base/error.h"
#include "engine/base/input_file.h"
#include "engine/base/yaml_structure.h"

namespace loci {
namespace {

constexpr const char* kFormat = "loci-learned-relation";
constexpr int kVersion = 1;

bool knownRelation(const std::string& r) {
  return r == "FOR" || r == "SUP" || r == "LOC" || r == "PRO" || r == "CON";
}

// Reads values out of the YAML tree, naming file, line and key path on any problem.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& path, const std::string& what) const {
    const YAML::Mark m = n.Mark();
    throw FormatError(file_, m.line >= 0 ? static_cast<std::size_t>(m.line) + 1 : 0, path + ": " + what);
  }
  YAML::Node child(const YAML::Node& map, const std::string& key, const std::string& path) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, path, "missing key '" + key + "'");
    return n;
  }
  std::string text(const YAML::Node& map, const std::string& key, const std::string& path) const {
    const YAML::Node n = child(map, key, path);
    if (!n.IsScalar()) fail(n, path + "/" + key, "expected a string");
    return n.as<std::string>();
  }
  double number(const YAML::Node& map, const std::string& key, const std::string& path) const {
    const YAML::Node n = child(map, key, path);
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(n, path + "/" + key, "expected a finite number");
    return v;
  }
  std::size_t count(const YAML::Node& map, const std::string& key, const std::string& path) const {
    const double v = number(map, key, path);
    if (v < 0 || v != std::floor(v) || v > 1e15) fail(map[key], path + "/" + key, "expected a whole number >= 0");
    return static_cast<std::size_t>(v);
  }

 private:
  std::string file_;
};

LearnedFeatureTerm readTerm(const Reader& rd, const YAML::Node& n, const std::string& path) {
  if (!n.IsMap()) rd.fail(n, path, "expected a mapping");
  LearnedFeatureTerm t;
  const double index = rd.number(n, "index", path);
  if (index < 1 || index > static_cast<double>(RelationFeatures::kCount) || index != std::floor(index))
    rd.fail(n["index"], path + "/index", "expected a feature index from 1 to 93");
  t.index = static_cast<std::size_t>(index);
  t.name = rd.text(n, "name", path);
  if (t.name != RelationFeatures::names()[t.index - 1])
    rd.fail(n["name"], path + "/name",
            "feature " + std::to_string(t.index) + " is '" + RelationFeatures::names()[t.index - 1] + "', not '" +
                t.name + "'");
  t.mean = rd.number(n, "mean", path);
  t.scale = rd.number(n, "scale", path);
  if (t.scale <= 0) rd.fail(n["scale"], path + "/scale", "expected a positive number");
  t.weight = rd.number(n, "weight", path);
  t.stddev = rd.number(n, "stddev", path);
  return t;
}

void readProvenance(const Reader& rd, const YAML::Node& n, LearnedModelProvenance& p) {
  const std::string path = "/provenance";
  if (!n.IsMap()) rd.fail(n, path, "expected a mapping");
  p.data = rd.text(n, "data", path);
  p.scenes = rd.count(n, "scenes", path);
  p.pairs = rd.count(n, "pairs", path);
  p.positives = rd.count(n, "positives", path);
  p.stop = rd.text(n, "stop", path);
  p.iterations = rd.count(n, "iterations", path);
  p.restarts = rd.count(n, "restarts", path);
  const YAML::Node ex = rd.child(n, "excluded_types", path);
  if (!ex.IsSequence()) rd.fail(ex, path + "/excluded_types", "expected a list");
  for (std::size_t i = 0; i < ex.size(); ++i) {
    if (!ex[i].IsScalar()) rd.fail(ex[i], path + "/excluded_types/" + std::to_string(i), "expected a string");
    p.excludedTypes.push_back(ex[i].as<std::string>());
  }
}

}  // namespace

double LearnedRelationModel::logit(const RelationFeatures::Vector& f) const {
  double a = bias;
  for (const auto& t : terms) a += t.weight * (f(static_cast<Eigen::Index>(t.index - 1)) - t.mean) / t.scale;
  return a;
}

double LearnedRelationModel::value(const RelationFeatures::Vector& f) const {
  const double a = logit(f);
  if (!std::isfinite(a)) return std::isnan(a) ? 0.0 : (a > 0 ? 1.0 : 0.0);
  return a >= 0 ? 1.0 / (1.0 + std::exp(-a)) : std::exp(a) / (1.0 + std::exp(a));
}

void LearnedRelationModel::save(const std::string& path) const {
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap << YAML::Key << "format" << YAML::Value << kFormat << YAML::Key << "version" << YAML::Value
    << kVersion << YAML::Key << "relation" << YAML::Value << relation << YAML::Key << "threshold" << YAML::Value
    << threshold << YAML::Key << "bias" << YAML::Value << bias << YAML::Key << "bias_stddev" << YAML::Value
    << biasStddev;
  y << YAML::Key << "features" << YAML::Value << YAML::BeginSeq;
  for (const auto& t : terms)
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "index" << YAML::Value << t.index << YAML::Key << "name"
      << YAML::Value << t.name << YAML::Key << "mean" << YAML::Value << t.mean << YAML::Key << "scale" << YAML::Value
      << t.scale << YAML::Key << "weight" << YAML::Value << t.weight << YAML::Key << "stddev" << YAML::Value
      << t.stddev << YAML::EndMap;
  y << YAML::EndSeq;
  const LearnedModelProvenance& p = provenance;
  y << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap << YAML::Key << "data" << YAML::Value << p.data
    << YAML::Key << "scenes" << YAML::Value << p.scenes << YAML::Key << "pairs" << YAML::Value << p.pairs << YAML::Key
    << "positives" << YAML::Value << p.positives << YAML::Key << "excluded_types" << YAML::Value << YAML::Flow
    << p.excludedTypes << YAML::Key << "stop" << YAML::Value << p.stop << YAML::Key << "iterations" << YAML::Value
    << p.iterations << YAML::Key << "restarts" << YAML::Value << p.restarts << YAML::EndMap;
  y << YAML::EndMap;
  std::ofstream out(path);
  out << "# A relation model learned by loci physics learn (docs/physics.md)\n" << y.c_str() << "\n";
  out.close();
  if (!out) throw Error("cannot write the learned model " + path);
}

LearnedRelationModel LearnedRelationModel::load(const std::string& path) {
  const std::string text = readRegularFile(path, YamlLimits{}.maxFileBytes, "learned model");
  if (const auto problem = findYamlStructureProblem(text, YamlLimits{}))
    throw FormatError(path, problem->line, "/" + problem->path + ": " + problem->message);
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw FormatError(path, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, "YAML syntax: " + e.msg);
  }
  const Reader rd(path);
  if (!doc.IsMap()) rd.fail(doc, "", "expected a mapping (a learned relation model)");
  if (rd.text(doc, "format", "") != kFormat) rd.fail(doc["format"], "/format", std::string("expected '") + kFormat + "'");
  if (rd.number(doc, "version", "") != kVersion) rd.fail(doc["version"], "/version", "expected version 1");
  LearnedRelationModel m;
  m.relation = rd.text(doc, "relation", "");
  if (!knownRelation(m.relation)) rd.fail(doc["relation"], "/relation", "expected FOR, SUP, LOC, PRO or CON");
  m.threshold = rd.number(doc, "threshold", "");
  m.bias = rd.number(doc, "bias", "");
  m.biasStddev = rd.number(doc, "bias_stddev", "");
  const YAML::Node fs = rd.child(doc, "features", "");
  if (!fs.IsSequence()) rd.fail(fs, "/features", "expected a list");
  for (std::size_t i = 0; i < fs.size(); ++i) {
    m.terms.push_back(readTerm(rd, fs[i], "/features/" + std::to_string(i)));
    for (std::size_t j = 0; j + 1 < m.terms.size(); ++j)
      if (m.terms[j].index == m.terms.back().index)
        rd.fail(fs[i], "/features/" + std::to_string(i), "feature " + std::to_string(m.terms[j].index) + " is listed twice");
  }
  readProvenance(rd, rd.child(doc, "provenance", ""), m.provenance);
  return m;
}

std::vector<LearnedRelationModel> LearnedRelationModel::loadAll(const std::vector<std::string>& paths) {
  std::vector<LearnedRelationModel> out;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    out.push_back(load(paths[i]));
    for (std::size_t j = 0; j < i; ++j)
      LOCI_REQUIRE(out[j].relation != out[i].relation,
                   paths[i] + ": a second model of " + out[i].relation + " (the first is " + paths[j] + ")");
  }
  return out;
}

void LearnedRelationModel::print(std::ostream& os) const {
  os << "LearnedRelationModel(" << relation << ", bias " << bias << ", " << terms.size() << " features:";
  for (const auto& t : terms) os << " " << t.index << ":" << t.name << "=" << t.weight;
  os << ")";
}

bool LearnedRelationModel::equals(const LearnedRelationModel& o, double tol) const {
  const auto near = [tol](double a, double b) { return std::abs(a - b) <= tol * std::max(1.0, std::abs(a)); };
  if (relation != o.relation || terms.size() != o.terms.size() || !near(threshold, o.threshold) || !near(bias, o.bias) ||
      !near(biasStddev, o.biasStddev))
    return false;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const auto &a = terms[i], &b = o.terms[i];
    if (a.index != b.index || a.name != b.name || !near(a.mean, b.mean) || !near(a.scale, b.scale) ||
        !near(a.weight, b.weight) || !near(a.stddev, b.stddev))
      return false;
  }
  return true;
}

const std::vector<std::string>& learnedOnOrder() {
  static const std::vector<std::string> order = {"FOR", "SUP"};
  return order;
}

const std::vector<std::string>& learnedInOrder() {
  static const std::vector<std::string> order = {"CON", "PRO"};
  return order;
}

const LearnedRelationModel* pickLearnedModel(const std::vector<LearnedRelationModel>& models,
                                             const std::vector<std::string>& order) {
  for (const std::string& r : order)
    for (const auto& m : models)
      if (m.relation == r) return &m;
  return nullptr;
}

}  // namespace loci
