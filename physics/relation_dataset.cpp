#include "physics/relation_dataset.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "engine/base/error.h"
#include "engine/base/json_access.h"
#include "perception/relation_features.h"

namespace loci {
namespace {

namespace ja = json_access;
using Json = nlohmann::json;

constexpr const char* kFormat = "loci-physics-relations";
constexpr std::size_t kRelations = kFunctionalRelations.size();

Json relationNames() {
  Json names = Json::array();
  for (FunctionalRelation r : kFunctionalRelations) names.push_back(functionalRelationName(r));
  return names;
}

void readHeader(const Json& j, RelationDatasetHeader& h) {
  ja::allowKeys(j, "", {"format", "version", "features", "relations", "seed", "scenes", "settings"});
  if (ja::string(ja::member(j, "", "format"), "/format") != kFormat)
    throw DataError("/format", std::string("not a relation data set (expected \"") + kFormat + "\")");
  if (ja::count(ja::member(j, "", "version"), "/version") != 1) throw DataError("/version", "unsupported version");
  if (ja::count(ja::member(j, "", "features"), "/features") != RelationFeatures::kCount)
    throw DataError("/features", "expected 93 features");
  if (ja::member(j, "", "relations") != relationNames())
    throw DataError("/relations", "expected [\"FOR\", \"SUP\", \"LOC\", \"PRO\", \"CON\"]");
  const Json& seed = ja::member(j, "", "seed");
  if (!seed.is_number_unsigned()) throw DataError("/seed", "expected a non-negative integer");
  h.seed = seed.get<std::uint64_t>();
  h.scenes = ja::count(ja::member(j, "", "scenes"), "/scenes");
  if (const Json* s = ja::optionalMember(j, "settings")) {
    ja::requireObject(*s, "/settings");
    h.settings = *s;
  }
}

BodyType bodyType(const Json& j, const std::string& path) {
  const std::string name = ja::string(j, path);
  const auto t = parseBodyType(name);
  if (!t) throw DataError(path, "unknown body type '" + name + "'");
  return *t;
}

// One scene line: appends its pairs' rows.
void readScene(const Json& j, std::size_t expected, RelationDataset& d, std::vector<double>& features,
               std::vector<double>& truths) {
  ja::allowKeys(j, "", {"scene", "settled", "objects", "pairs"});
  const std::size_t scene = ja::count(ja::member(j, "", "scene"), "/scene");
  if (scene != expected) throw DataError("/scene", "expected scene " + std::to_string(expected) + ", got " + std::to_string(scene));
  if (!ja::boolean(ja::member(j, "", "settled"), "/settled")) ++d.scenesUnsettled;
  const Json& objects = ja::member(j, "", "objects");
  ja::requireArray(objects, "/objects");
  const Json& pairs = ja::member(j, "", "pairs");
  ja::requireArray(pairs, "/pairs");
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::string p = ja::at("/pairs", k);
    const Json& pj = pairs[k];
    ja::allowKeys(pj, p, {"o", "o2", "types", "truth", "features"});
    RelationPair pair;
    pair.scene = static_cast<std::uint32_t>(scene);
    pair.o = ja::id(ja::member(pj, p, "o"), ja::at(p, "o"));
    pair.landmark = ja::id(ja::member(pj, p, "o2"), ja::at(p, "o2"));
    if (pair.o == 0 || pair.o >= objects.size()) throw DataError(ja::at(p, "o"), "o must be an object (1 .. objects - 1)");
    if (pair.landmark >= objects.size() || pair.landmark == pair.o)
      throw DataError(ja::at(p, "o2"), "o2 must be another body of the scene");
    const Json& types = ja::member(pj, p, "types");
    if (!types.is_array() || types.size() != 2) throw DataError(ja::at(p, "types"), "expected [type of o, type of o2]");
    pair.typeO = bodyType(types[0], ja::at(ja::at(p, "types"), 0));
    pair.typeLandmark = bodyType(types[1], ja::at(ja::at(p, "types"), 1));
    const Json& t = ja::member(pj, p, "truth");
    if (!t.is_array() || t.size() != kRelations) throw DataError(ja::at(p, "truth"), "expected 5 values (FOR, SUP, LOC, PRO, CON)");
    for (std::size_t r = 0; r < kRelations; ++r)
      truths.push_back(t[r].is_null() ? std::numeric_limits<double>::quiet_NaN()
                                      : ja::probability(t[r], ja::at(ja::at(p, "truth"), r)));
    const Json& f = ja::member(pj, p, "features");
    if (!f.is_array() || f.size() != RelationFeatures::kCount)
      throw DataError(ja::at(p, "features"), "expected 93 numbers");
    for (std::size_t i = 0; i < f.size(); ++i) features.push_back(ja::number(f[i], ja::at(ja::at(p, "features"), i)));
    d.pairs.push_back(pair);
  }
}

Eigen::MatrixXd rows(const std::vector<double>& v, std::size_t cols) {
  const auto n = static_cast<Eigen::Index>(v.size() / cols);
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.data(), n,
                                                                                                static_cast<Eigen::Index>(cols));
}

void appendNumber(std::string& s, double v, const char* format) {
  if (std::isnan(v)) {
    s += "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  s += buf;
}

}  // namespace

Eigen::VectorXd RelationDataset::targets(FunctionalRelation r, double threshold) const {
  const Eigen::VectorXd v = truths.col(static_cast<Eigen::Index>(relationIndex(r)));
  LOCI_REQUIRE(!v.hasNaN(), "relation data: " + functionalRelationName(r) + " was not measured in this data set");
  return (v.array() >= threshold).cast<double>();
}

std::vector<std::size_t> RelationDataset::rowsWithout(const std::vector<BodyType>& types) const {
  const std::set<BodyType> excluded(types.begin(), types.end());
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < pairs.size(); ++i)
    if (!excluded.count(pairs[i].typeO) && !excluded.count(pairs[i].typeLandmark)) out.push_back(i);
  return out;
}

void RelationDataset::append(const RelationDataset& other) {
  pairs.insert(pairs.end(), other.pairs.begin(), other.pairs.end());
  Eigen::MatrixXd f(features.rows() + other.features.rows(), static_cast<Eigen::Index>(RelationFeatures::kCount));
  Eigen::MatrixXd t(truths.rows() + other.truths.rows(), static_cast<Eigen::Index>(kRelations));
  if (features.rows() > 0) f.topRows(features.rows()) = features, t.topRows(truths.rows()) = truths;
  if (other.features.rows() > 0) f.bottomRows(other.features.rows()) = other.features, t.bottomRows(other.truths.rows()) = other.truths;
  features = std::move(f);
  truths = std::move(t);
  scenesRead += other.scenesRead;
  scenesUnsettled += other.scenesUnsettled;
}

RelationDataset RelationDataset::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FormatError(path, 0, "cannot open the relation data file");
  RelationDataset d;
  std::vector<double> features, truths;
  std::string line;
  std::size_t lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty()) continue;
    Json j;
    try {
      j = Json::parse(line);
    } catch (const Json::parse_error& e) {
      throw FormatError(path, lineNo, std::string("not JSON: ") + e.what());
    }
    try {
      if (lineNo == 1) readHeader(j, d.header);
      else readScene(j, d.scenesRead++, d, features, truths);
    } catch (const DataError& e) {
      throw FormatError(path, lineNo, e.what());
    }
  }
  if (lineNo == 0) throw FormatError(path, 0, "empty relation data file (no header line)");
  d.features = rows(features, RelationFeatures::kCount);
  d.truths = rows(truths, kRelations);
  return d;
}

RelationDataWriter::RelationDataWriter(const std::string& path, const RelationDatasetHeader& h) : path_(path), out_(path) {
  if (!out_) throw Error("cannot write the relation data file " + path);
  Json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["features"] = RelationFeatures::kCount;
  j["relations"] = relationNames();
  j["seed"] = h.seed;
  j["scenes"] = h.scenes;
  j["settings"] = h.settings;
  out_ << j.dump() << "\n";
}

void RelationDataWriter::writeScene(std::size_t scene, bool settled, const nlohmann::json& objects,
                                    const std::vector<RelationPair>& pairs, const Eigen::MatrixXd& features,
                                    const Eigen::MatrixXd& truths) {
  LOCI_REQUIRE(features.rows() == static_cast<Eigen::Index>(pairs.size()) && truths.rows() == features.rows(),
               "RelationDataWriter: one row of features and truths per pair");
  LOCI_REQUIRE(features.allFinite(), "RelationDataWriter: scene " + std::to_string(scene) + " has a non-finite feature");
  std::string s = "{\"scene\":" + std::to_string(scene) + ",\"settled\":" + (settled ? "true" : "false") +
                  ",\"objects\":" + objects.dump() + ",\"pairs\":[";
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    s += (k ? ",{\"o\":" : "{\"o\":") + std::to_string(pairs[k].o) + ",\"o2\":" + std::to_string(pairs[k].landmark) +
         ",\"types\":[\"" + bodyTypeName(pairs[k].typeO) + "\",\"" + bodyTypeName(pairs[k].typeLandmark) + "\"],\"truth\":[";
    for (Eigen::Index r = 0; r < truths.cols(); ++r) {
      if (r) s += ',';
      appendNumber(s, truths(i, r), "%.4g");
    }
    s += "],\"features\":[";
    for (Eigen::Index f = 0; f < features.cols(); ++f) {
      if (f) s += ',';
      appendNumber(s, features(i, f), "%.6g");
    }
    s += "]}";
  }
  s += "]}\n";
  out_ << s;
  if (!out_) throw Error("cannot write the relation data file " + path_);
}

void RelationDataWriter::close() {
  out_.flush();
  if (!out_) throw Error("cannot write the relation data file " + path_);
  out_.close();
}

}  // namespace loci
