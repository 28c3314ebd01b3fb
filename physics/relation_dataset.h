// The relation data set: one row per ordered pair (o, o') of a simulated scene, o an
// object and o' another object or the table, with the 93 features of the noisy static
// scene and the five measured ground truths. Stored as JSON Lines (docs/physics.md):
//
//   {"format": "loci-physics-relations", "version": 1, "features": 93, "seed": 7, ...}
//   {"scene": 0, "settled": true, "objects": [...], "pairs": [{"o": 1, "o2": 0,
//     "types": ["box", "table"], "truth": [1, 1, 1, 0, 0.05], "features": [...]}, ...]}
//
// one header line, then one line per scene in order. A truth not measured is null (NaN
// in memory). Reading checks everything: a malformed file throws FormatError naming the
// file, the line and the JSON path of the bad value, e.g.
//   data.jsonl:3: /pairs/2/features/17: expected a number
#pragma once

#include <array>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "physics/body_shape.h"
#include "physics/functional_relation.h"

namespace loci {

struct RelationPair {
  std::uint32_t scene = 0;
  std::uint32_t o = 0, landmark = 0;  // body indices in the scene (0: the table)
  BodyType typeO = BodyType::Box, typeLandmark = BodyType::Table;
};

struct RelationDatasetHeader {
  std::uint64_t seed = 0;
  std::size_t scenes = 0;  // as requested; the file holds one line for each
  nlohmann::json settings = nlohmann::json::object();  // the simulation's parameters, for the record
};

// What an interrupted data file holds, for `loci physics simulate --resume`: its header,
// its complete scene lines and where they end. Only a cut LAST line (bytes after the
// final newline: every line is written whole with its newline) is dropped.
struct RelationDataPrefix {
  RelationDatasetHeader header;
  std::string headerLine;   // the header line as written, "" when the file has none complete
  std::size_t scenes = 0;   // complete scene lines: scenes 0 .. scenes - 1
  std::uintmax_t bytes = 0; // length of the complete lines, newlines included
  bool cutLastLine = false; // bytes followed that are not a complete line
};

// What differs between a file's header and the header of a command (seed, then each
// setting: "settings.measured: [\"FOR\"] in the file, [\"FOR\",\"SUP\"] here"), "" when
// they match. The scene count is not compared; features and relations are checked by
// the reader.
std::string headerMismatch(const RelationDatasetHeader& file, const RelationDatasetHeader& command);

class RelationDataset {
 public:
  RelationDatasetHeader header;
  std::vector<RelationPair> pairs;
  Eigen::MatrixXd features;  // pairs.size() x 93
  Eigen::MatrixXd truths;    // pairs.size() x 5, columns in kFunctionalRelations order; NaN: not measured
  std::size_t scenesRead = 0, scenesUnsettled = 0;

  std::size_t size() const { return pairs.size(); }
  // The ground truth of one relation, thresholded: 1 when >= threshold. Throws
  // InvalidArgument when a pair has no measured value for it.
  Eigen::VectorXd targets(FunctionalRelation r, double threshold = 0.5) const;
  // The rows whose pair involves none of `types` (neither o nor o').
  std::vector<std::size_t> rowsWithout(const std::vector<BodyType>& types) const;
  // The rows of the scenes none of whose pairs involves one of `types`: a depleted data
  // set of scenes lacking those types, as the reference's generalisation test.
  std::vector<std::size_t> rowsOfScenesWithout(const std::vector<BodyType>& types) const;
  // Appends rows of another data set (scene numbers are kept).
  void append(const RelationDataset& other);

  // Throws FormatError (file:line: /json/path: what) for a malformed file.
  static RelationDataset load(const std::string& path);
  // Checks every complete line of a file as load() does, keeping none of the rows; a
  // cut last line is not read. A file with no complete line must be the start of a
  // header. Throws FormatError for a bad complete line.
  static RelationDataPrefix scanPrefix(const std::string& path);
  // The rows as one CSV table (docs/physics.md): scene, o, o2, type_o, type_o2, the five
  // truths (empty when not measured), then the 93 features by name. Throws Error when
  // the file cannot be written.
  void writeCsv(const std::string& path) const;
};

// Writes a data set line by line (scenes arrive in order from the simulator).
class RelationDataWriter {
 public:
  // Throws Error when the file cannot be opened.
  RelationDataWriter(const std::string& path, const RelationDatasetHeader& header);
  // Continues an interrupted file: keeps the complete scenes of `keep` (scanPrefix of
  // the same path), drops what follows them and writes `header` in place of the old
  // header line, so the file reads as if one run had written it.
  RelationDataWriter(const std::string& path, const RelationDatasetHeader& header, const RelationDataPrefix& keep);
  // One scene's line: objects (for the record) and pairs (row i of features/truths).
  void writeScene(std::size_t scene, bool settled, const nlohmann::json& objects, const std::vector<RelationPair>& pairs,
                  const Eigen::MatrixXd& features, const Eigen::MatrixXd& truths);
  // Flushes; throws Error when the data did not reach the file.
  void close();

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace loci
