// libDAI's .fg factor-graph format.
//
//   # optional comment lines, only at the top
//   F                      number of factors
//   (blank line)
//   then F blocks, separated by blank lines:
//   k                      number of variables of the factor
//   l1 .. lk               variable labels (non-negative integers)
//   c1 .. ck               their cardinalities
//   m                      number of listed entries
//   m lines `index value`  index in the table, FIRST variable (l1) changing fastest;
//                          entries not listed are 0
//
// Reading: variable i of the graph is the i-th smallest label (numerically), named by
// the label as written ("7"), with states "0", "1", ...; factors keep the file's order.
// A label's cardinality must agree across factors. Every error throws FormatError
// naming the file, line and column.
//
// Writing: a variable's label is its name when every name is a canonical non-negative
// integer and the names increase with the VarId (the graphs the reader makes);
// otherwise the VarId. Log-space factors are written as linear potentials; only
// nonzero entries are listed, with 17 significant digits, so reading a written file
// gives an equal graph. Variables in no factor cannot be represented (InvalidArgument).
#pragma once

#include <iosfwd>
#include <string>

#include "engine/graph/factor_graph.h"
#include "engine/io/io_limits.h"

namespace loci {

// `source` names the stream in error messages. Sizes are checked against the bytes
// left and `limits` before they are allocated.
FactorGraph readFg(std::istream& in, const std::string& source, const IoLimits& limits = {});
FactorGraph readFgFile(const std::string& path, const IoLimits& limits = {});

void writeFg(std::ostream& out, const FactorGraph& g);
void writeFgFile(const std::string& path, const FactorGraph& g);

}  // namespace loci
