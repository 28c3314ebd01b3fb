// The compiled worked examples (examples/cpp, examples/c; docs/examples.md) run as a user
// runs them, and what they print is checked: the C++ example's exact column against an
// enumeration of the model it saves, under the evidence it prints; its BP column near
// that; and the C example's table against the C++ one's.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "engine/exact/brute_force.h"
#include "engine/graph/evidence.h"
#include "engine/io/model_file.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace {

// One printed row: variable, state, exact marginal, BP marginal.
struct Row {
  std::string var, state;
  double exact = 0.0, bp = 0.0;
};

struct Printed {
  std::vector<Row> rows;
  std::string evidenceVar, evidenceState;
};

// The rows of the examples' table and their "evidence: NAME = STATE" line.
Printed parse(const std::string& out) {
  Printed p;
  std::istringstream in(out);
  std::string line;
  bool table = false;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == "evidence:") {
      std::string eq;
      words >> p.evidenceVar >> eq >> p.evidenceState;
    } else if (first == "variable") {
      table = true;
    } else if (table) {
      Row r{first, "", NAN, NAN};
      if (!(words >> r.state >> r.exact >> r.bp)) break;  // the table ends at the first other line
      p.rows.push_back(r);
    }
  }
  return p;
}

// The variables' names and state lists in the printed (id) order.
std::vector<std::pair<std::string, std::vector<std::string>>> variablesOf(const Printed& p) {
  std::vector<std::pair<std::string, std::vector<std::string>>> vars;
  for (const Row& r : p.rows) {
    if (vars.empty() || vars.back().first != r.var) vars.push_back({r.var, {}});
    vars.back().second.push_back(r.state);
  }
  return vars;
}

Printed runExample(const std::string& command) {
  const auto r = loci::testing::runCommand(command);
  EXPECT_EQ(r.exitCode, 0) << command << "\n" << r.out << r.err;
  return parse(r.out);
}

TEST(CompiledExamples, CppExactMatchesEnumerationOfItsModel) {
  loci::testing::TempDir tmp("loci-example-cpp");
  const std::string fg = (tmp.path() / "mug_search.fg").string();
  const Printed p = runExample(std::string(LOCI_EXAMPLE_CPP) + " " + fg);
  const auto vars = variablesOf(p);
  const loci::FactorGraph g = loci::readModelFile(fg);  // .fg keeps no names: ids are the print order
  ASSERT_EQ(vars.size(), g.numVariables());
  ASSERT_EQ(g.numFactors(), 7u);
  loci::Evidence e;
  bool found = false;
  for (loci::VarId v = 0; v < vars.size(); ++v) {
    ASSERT_EQ(vars[v].second.size(), g.variable(v).card()) << vars[v].first;
    for (std::size_t s = 0; s < vars[v].second.size(); ++s)
      if (vars[v].first == p.evidenceVar && vars[v].second[s] == p.evidenceState) e.clamp(v, s), found = true;
  }
  ASSERT_TRUE(found) << "evidence " << p.evidenceVar << " = " << p.evidenceState << " names no printed state";

  const loci::InferenceResult want = loci::BruteForce().run(g, e);
  std::size_t row = 0;
  double bpGap = 0.0;
  for (loci::VarId v = 0; v < g.numVariables(); ++v)
    for (std::size_t s = 0; s < g.variable(v).card(); ++s, ++row) {
      EXPECT_NEAR(p.rows[row].exact, want.marginals[v][s], 1e-9) << p.rows[row].var << "=" << p.rows[row].state;
      EXPECT_NEAR(p.rows[row].bp, want.marginals[v][s], 0.05) << p.rows[row].var << "=" << p.rows[row].state;
      bpGap = std::max(bpGap, std::abs(p.rows[row].bp - want.marginals[v][s]));
    }
  // The evidence is a clamp, and the model's loop makes BP approximate, not exact.
  EXPECT_EQ(want.marginals[e.hard().begin()->first][e.hard().begin()->second], 1.0);
  EXPECT_GT(bpGap, 1e-6);
}

TEST(CompiledExamples, CPrintsTheCppTable) {
  const Printed cpp = runExample(LOCI_EXAMPLE_CPP);
  const Printed c = runExample(LOCI_EXAMPLE_C);
  ASSERT_EQ(c.rows.size(), cpp.rows.size());
  ASSERT_FALSE(c.rows.empty());
  EXPECT_EQ(c.evidenceVar + "=" + c.evidenceState, cpp.evidenceVar + "=" + cpp.evidenceState);
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    EXPECT_EQ(c.rows[i].var + "=" + c.rows[i].state, cpp.rows[i].var + "=" + cpp.rows[i].state);
    EXPECT_NEAR(c.rows[i].exact, cpp.rows[i].exact, 1e-9) << c.rows[i].var;
    // Another schedule and tolerance (the C API's defaults), the same fixed point.
    EXPECT_NEAR(c.rows[i].bp, cpp.rows[i].bp, 1e-6) << c.rows[i].var;
  }
}

}  // namespace
