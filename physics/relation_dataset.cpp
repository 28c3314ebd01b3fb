#include "physics/relation_dataset.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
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

void readHeader(const ja::Node& j, RelationDatasetHeader& h) {
  j.allowKeys({"format", "version", "features", "relations", "seed", "scenes", "settings"});
  if (j["format"].string() != kFormat)
    j["format"].fail(std::string("not a relation data set (expected \"") + kFormat + "\")");
  if (j["version"].count() != 1) j["version"].fail("unsupported version");
  if (j["features"].count() != RelationFeatures::kCount) j["features"].fail("expected 93 features");
  if (j["relations"].json() != relationNames())
    j["relations"].fail("expected [\"FOR\", \"SUP\", \"LOC\", \"PRO\", \"CON\"]");
  const ja::Node seed = j["seed"];
  if (!seed.json().is_number_unsigned()) seed.fail("expected a non-negative integer");
  h.seed = seed.json().get<std::uint64_t>();
  h.scenes = j["scenes"].count();
  if (const auto s = j.find("settings")) {
    s->requireObject();
    h.settings = s->json();
  }
}

BodyType bodyType(const ja::Node& j) {
  const std::string name = j.string();
  const auto t = parseBodyType(name);
  if (!t) j.fail("unknown body type '" + name + "'");
  return *t;
}

// One scene line: appends its pairs' rows.
void readScene(const ja::Node& j, std::size_t expected, RelationDataset& d, std::vector<double>& features,
               std::vector<double>& truths) {
  j.allowKeys({"scene", "settled", "objects", "pairs"});
  const std::size_t scene = j["scene"].count();
  if (scene != expected)
    j["scene"].fail("expected scene " + std::to_string(expected) + ", got " + std::to_string(scene));
  if (!j["settled"].boolean()) ++d.scenesUnsettled;
  const std::size_t objects = j["objects"].elements().size();
  for (const ja::Node& pj : j["pairs"].elements()) {
    pj.allowKeys({"o", "o2", "types", "truth", "features"});
    RelationPair pair;
    pair.scene = static_cast<std::uint32_t>(scene);
    pair.o = pj["o"].id();
    pair.landmark = pj["o2"].id();
    if (pair.o == 0 || pair.o >= objects) pj["o"].fail("o must be an object (1 .. objects - 1)");
    if (pair.landmark >= objects || pair.landmark == pair.o) pj["o2"].fail("o2 must be another body of the scene");
    const std::vector<ja::Node> types = pj["types"].elements(2);
    pair.typeO = bodyType(types[0]);
    pair.typeLandmark = bodyType(types[1]);
    for (const ja::Node& t : pj["truth"].elements(kRelations))
      truths.push_back(t.json().is_null() ? std::numeric_limits<double>::quiet_NaN() : t.probability());
    for (const ja::Node& f : pj["features"].elements(RelationFeatures::kCount)) features.push_back(f.number());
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

// Parses line `lineNo` of a data file into d: line 1 the header, the others scenes.
void readLine(const std::string& line, const std::string& path, std::size_t lineNo, RelationDataset& d,
              std::vector<double>& features, std::vector<double>& truths) {
  Json j;
  try {
    j = Json::parse(line);
  } catch (const Json::parse_error& e) {
    throw FormatError(path, lineNo, std::string("not JSON: ") + e.what());
  }
  try {
    const ja::Node root(j);
    if (lineNo == 1) readHeader(root, d.header);
    else readScene(root, d.scenesRead++, d, features, truths);
  } catch (const DataError& e) {
    throw FormatError(path, lineNo, e.what());
  }
}

std::string headerLine(const RelationDatasetHeader& h) {
  Json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["features"] = RelationFeatures::kCount;
  j["relations"] = relationNames();
  j["seed"] = h.seed;
  j["scenes"] = h.scenes;
  j["settings"] = h.settings;
  return j.dump();
}

}  // namespace

std::string headerMismatch(const RelationDatasetHeader& file, const RelationDatasetHeader& command) {
  std::string out;
  auto differ = [&out](const std::string& what, const Json& a, const Json& b) {
    if (a == b) return;
    out += (out.empty() ? "" : "; ") + what + ": " + (a.is_null() ? "none" : a.dump()) + " in the file, " +
           (b.is_null() ? "none" : b.dump()) + " here";
  };
  differ("seed", file.seed, command.seed);
  std::set<std::string> keys;
  for (const auto& [k, v] : file.settings.items()) keys.insert(k);
  for (const auto& [k, v] : command.settings.items()) keys.insert(k);
  for (const std::string& k : keys)
    differ("settings." + k, file.settings.value(k, Json()), command.settings.value(k, Json()));
  return out;
}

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

std::vector<std::size_t> RelationDataset::rowsOfScenesWithout(const std::vector<BodyType>& types) const {
  std::set<std::uint32_t> dropped;
  const std::vector<std::size_t> kept = rowsWithout(types);
  std::vector<bool> keep(pairs.size(), false);
  for (std::size_t i : kept) keep[i] = true;
  for (std::size_t i = 0; i < pairs.size(); ++i)
    if (!keep[i]) dropped.insert(pairs[i].scene);
  std::vector<std::size_t> out;
  for (std::size_t i : kept)
    if (!dropped.count(pairs[i].scene)) out.push_back(i);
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
    if (!line.empty()) readLine(line, path, lineNo, d, features, truths);
  }
  if (lineNo == 0) throw FormatError(path, 0, "empty relation data file (no header line)");
  d.features = rows(features, RelationFeatures::kCount);
  d.truths = rows(truths, kRelations);
  return d;
}

RelationDataPrefix RelationDataset::scanPrefix(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, "cannot open the relation data file");
  RelationDataPrefix p;
  RelationDataset d;
  std::vector<double> features, truths;
  std::string line;
  std::size_t lineNo = 0;
  while (std::getline(in, line)) {
    if (in.eof()) {  // no newline after it: the run was stopped while writing it
      p.cutLastLine = true;
      break;
    }
    ++lineNo;
    p.bytes += line.size() + 1;
    if (line.empty()) continue;
    readLine(line, path, lineNo, d, features, truths);
    if (lineNo == 1) p.headerLine = line;
    features.clear();  // checked, not kept: a 5,000-scene file need not fit in memory
    truths.clear();
    d.pairs.clear();
  }
  if (p.headerLine.empty() && p.cutLastLine) {
    // Stopped while writing the header: it must be the start of one (the keys are sorted).
    const std::string start = std::string("{\"features\":") + std::to_string(RelationFeatures::kCount) +
                              ",\"format\":\"" + kFormat + "\"";
    if (start.rfind(line.substr(0, start.size()), 0) != 0)
      throw FormatError(path, 1, std::string("not a relation data set (expected \"") + kFormat + "\")");
  }
  p.header = d.header;
  p.scenes = d.scenesRead;
  return p;
}

void RelationDataset::writeCsv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw Error("cannot write the CSV file " + path);
  std::string s = "scene,o,o2,type_o,type_o2";
  for (FunctionalRelation r : kFunctionalRelations) s += "," + functionalRelationName(r);
  for (const std::string& name : RelationFeatures::names()) s += "," + name;
  out << s << "\n";
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const RelationPair& p = pairs[k];
    const auto i = static_cast<Eigen::Index>(k);
    s = std::to_string(p.scene) + "," + std::to_string(p.o) + "," + std::to_string(p.landmark) + "," +
        bodyTypeName(p.typeO) + "," + bodyTypeName(p.typeLandmark);
    for (Eigen::Index r = 0; r < truths.cols(); ++r) {
      s += ',';
      if (!std::isnan(truths(i, r))) appendNumber(s, truths(i, r), "%.4g");
    }
    for (Eigen::Index f = 0; f < features.cols(); ++f) {
      s += ',';
      appendNumber(s, features(i, f), "%.6g");
    }
    out << s << "\n";
  }
  out.flush();
  if (!out) throw Error("cannot write the CSV file " + path);
}

RelationDataWriter::RelationDataWriter(const std::string& path, const RelationDatasetHeader& h) : path_(path), out_(path) {
  if (!out_) throw Error("cannot write the relation data file " + path);
  out_ << headerLine(h) << "\n";
}

RelationDataWriter::RelationDataWriter(const std::string& path, const RelationDatasetHeader& h,
                                       const RelationDataPrefix& keep)
    : path_(path) {
  namespace fs = std::filesystem;
  const std::string line = headerLine(h);
  std::error_code ec;
  if (keep.headerLine.empty()) {
    out_.open(path, std::ios::binary | std::ios::trunc);  // nothing complete: start over
    out_ << line << "\n";
  } else if (keep.headerLine == line) {
    fs::resize_file(path, keep.bytes, ec);  // drop the cut line; the rest stays as it is
    if (!ec) out_.open(path, std::ios::binary | std::ios::app);
  } else {
    // Another header (another scene count): a copy with the new header replaces the file.
    const std::string tmp = path + ".resume-tmp";
    {
      std::ifstream in(path, std::ios::binary);
      std::ofstream copy(tmp, std::ios::binary | std::ios::trunc);
      in.seekg(static_cast<std::streamoff>(keep.headerLine.size() + 1));
      copy << line << "\n";
      std::vector<char> buf(1 << 20);
      for (std::uintmax_t left = keep.bytes - keep.headerLine.size() - 1; left > 0 && in && copy;) {
        const auto n = static_cast<std::streamsize>(std::min<std::uintmax_t>(left, buf.size()));
        in.read(buf.data(), n);
        copy.write(buf.data(), in.gcount());
        left -= static_cast<std::uintmax_t>(in.gcount());
        if (in.gcount() == 0) break;
      }
      copy.flush();
      if (!in || !copy) throw Error("cannot rewrite the relation data file " + path + " (through " + tmp + ")");
    }
    fs::rename(tmp, path, ec);
    if (!ec) out_.open(path, std::ios::binary | std::ios::app);
  }
  if (ec || !out_) throw Error("cannot write the relation data file " + path + (ec ? ": " + ec.message() : ""));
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
