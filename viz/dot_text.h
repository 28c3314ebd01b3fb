// Text helpers of the Graphviz DOT writers (area_graph_dot, factor_graph_dot).
#pragma once

#include <string>

namespace loci::viz {

// s as a DOT double-quoted string: '"' and '\' escaped, a line break as \n.
std::string dotQuoted(const std::string& s);

}  // namespace loci::viz
