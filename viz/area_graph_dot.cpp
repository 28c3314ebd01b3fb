#include "viz/area_graph_dot.h"

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/base/error.h"
#include "viz/category_palette.h"
#include "viz/dot_text.h"

namespace loci::viz {


std::string areaGraphDot(const std::vector<AreaGraphNode>& nodes, const std::vector<AreaGraphEdge>& edges,
                         const AreaGraphDotParams& p) {
  std::set<unsigned> ids;
  for (const auto& n : nodes) LOCI_REQUIRE(ids.insert(n.id).second, "area graph: area " + std::to_string(n.id) + " given twice");
  for (const auto& e : edges)
    LOCI_REQUIRE(ids.count(e.a) && ids.count(e.b), "area graph: a door joins an unknown area");
  std::ostringstream os;
  os << "graph " << dotQuoted(p.graphName) << " {\n"
     << "  graph [overlap=false, splines=true, fontname=\"sans-serif\"];\n"
     << "  node [shape=box, style=\"rounded,filled\", fontname=\"sans-serif\", fontsize=11];\n"
     << "  edge [fontname=\"sans-serif\", fontsize=9, color=\"#555555\"];\n";
  for (const auto& n : nodes) {
    std::string label = "area " + std::to_string(n.id);
    if (!n.name.empty()) label += " (" + n.name + ")";
    if (!n.category.empty()) {
      label += "\n" + n.category;
      if (n.probability) {
        char buf[16];
        std::snprintf(buf, sizeof buf, " %.2f", *n.probability);
        label += buf;
      }
    }
    if (n.truth) label += "\ntruth: " + *n.truth;
    os << "  a" << n.id << " [label=" << dotQuoted(label);
    os << ", fillcolor=" << dotQuoted(n.categoryIndex ? categoryHex(*n.categoryIndex, 0.6) : "#eeeeee");
    if (n.truth && *n.truth != n.category) os << ", color=\"#d00000\", penwidth=2.5";
    if (n.position) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.1f,%.1f!", n.position->first * p.pointsPerMetre,
                    n.position->second * p.pointsPerMetre);
      os << ", pos=" << dotQuoted(buf);
    }
    os << "];\n";
  }
  for (const auto& e : edges) {
    os << "  a" << e.a << " -- a" << e.b;
    if (!e.label.empty()) os << " [label=" << dotQuoted(e.label) << "]";
    os << ";\n";
  }
  os << "}\n";
  return os.str();
}

void writeTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw Error("cannot write " + path);
  out << text;
  if (!out) throw Error("cannot write " + path);
}

}  // namespace loci::viz
