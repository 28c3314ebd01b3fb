// The area graph as Graphviz DOT: areas as nodes labelled with their id and a category
// label (with its probability when given), filled with the category's colour (the belief
// plot's palette) lightened; doors as undirected edges, labelled with their door places.
// Nodes with a known ground truth that differs from the label get a red border. Takes
// plain data. Positions, when given, become `pos` attributes (honoured by neato -n).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace loci::viz {

struct AreaGraphNode {
  unsigned id = 0;
  std::string name;                    // e.g. the room id; optional
  std::string category;                // the label shown (e.g. the MAP category)
  std::optional<std::size_t> categoryIndex;  // for the colour
  std::optional<double> probability;   // of `category`
  std::optional<std::string> truth;    // ground-truth category, when known
  std::optional<std::pair<double, double>> position;  // metres
};

struct AreaGraphEdge {
  unsigned a = 0, b = 0;
  std::string label;  // e.g. the door places
};

struct AreaGraphDotParams {
  std::string graphName = "areas";
  double pointsPerMetre = 20;  // scale of `pos` attributes
};

std::string areaGraphDot(const std::vector<AreaGraphNode>& nodes, const std::vector<AreaGraphEdge>& edges,
                         const AreaGraphDotParams& p = {});
// Writes text to a file; throws loci::Error when it cannot.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace loci::viz
