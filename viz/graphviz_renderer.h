// Runs Graphviz (when installed) to turn a DOT file into a PNG. The program is looked
// up on PATH and run directly (no shell); a missing Graphviz is a normal outcome, not
// an error, so callers can skip the picture cleanly.
#pragma once

#include <string>

namespace loci::viz {

enum class RenderStatus { Rendered, NotInstalled, Failed };

struct GraphvizParams {
  std::string program = "dot";  // "neato" to honour node positions
  bool usePositions = false;    // pass -n (positions given in points, neato only)
};

class GraphvizRenderer {
 public:
  // The program's full path on PATH, or "" when not found.
  static std::string find(const std::string& program);
  static RenderStatus renderPng(const std::string& dotPath, const std::string& pngPath, const GraphvizParams& p = {});
};

}  // namespace loci::viz
