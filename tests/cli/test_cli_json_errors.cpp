// Errors under --json (docs/cli.md): one JSON object on stderr, {"error": {"kind",
// "message", and file, line, column, path where they apply}}, stdout empty, the exit
// status the same as without --json; for usage, model, format, data and inconsistent
// evidence errors, across subcommands.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

using testing::cli;
using testing::runCommand;

const std::string kSrc = LOCI_SOURCE_DIR;
const std::string kAxioms = kSrc + "/models/spatial_axioms.loci";
const std::string kScene3 = kSrc + "/tests/dsl/data/scene3.json";

// Runs `args` with and without --json: the same status, and under --json the error
// object (checked to be the only thing printed), which is returned.
nlohmann::json jsonError(const std::string& args, int status) {
  SCOPED_TRACE(args);
  const auto text = runCommand(cli() + " " + args);
  EXPECT_EQ(text.exitCode, status) << text.err;
  EXPECT_EQ(text.err.find("{\"error\""), std::string::npos) << text.err;
  const auto r = runCommand(cli() + " " + args + " --json");
  EXPECT_EQ(r.exitCode, status) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  const auto j = nlohmann::json::parse(r.err, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.err;
  if (j.is_discarded() || !j.contains("error")) return nlohmann::json::object();
  const auto& e = j["error"];
  EXPECT_TRUE(e["kind"].is_string());
  EXPECT_TRUE(e["message"].is_string());
  for (const auto& [key, value] : e.items()) EXPECT_FALSE(value.is_null()) << key << " is null rather than absent";
  return e;
}

TEST(JsonErrors, UsageErrorsInSeveralSubcommands) {
  for (const std::string& args : {"infer " + kSrc + "/examples/engine/sprinkler.uai --method nosuch",
                                 "check " + kAxioms + " --no-such-flag", std::string("search plan --depth 3"),
                                 "query " + kAxioms + " --instances " + kScene3 + " --query 'Nope(A)'",
                                 std::string("kb --kb /nonexistent/kb.yaml"), std::string("map run --kb")}) {
    const auto e = jsonError(args, 2);
    EXPECT_EQ(e.value("kind", ""), "usage") << args;
    EXPECT_FALSE(e.contains("file")) << args;
  }
  // A command without --json of its own still answers in JSON when given it.
  const auto r = runCommand(cli() + " sample " + kAxioms + " --instances " + kScene3 + " --out /tmp/x.json --json");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(nlohmann::json::parse(r.err)["error"]["kind"], "usage") << r.err;
}

TEST(JsonErrors, ModelErrorsCarryTheirPosition) {
  const testing::TempDir dir("loci-json-errors-model");
  const std::string model = dir.write("bad.loci", "var Foo(x: Thing) : bool\nfactor Foo(x) ~ ;\n");
  for (const std::string& command : {"check " + model, "ground " + model + " --instances " + kScene3,
                                    "query " + model + " --instances " + kScene3}) {
    const auto e = jsonError(command, 1);
    EXPECT_EQ(e.value("kind", ""), "model") << command;
    EXPECT_EQ(e.value("file", ""), model) << command;
    EXPECT_EQ(e.value("line", 0), 1) << command;
    EXPECT_GT(e.value("column", 0), 1) << command;
    EXPECT_NE(e.value("message", "").find("expected ';'"), std::string::npos) << command;
    EXPECT_EQ(e.value("message", "").find(model), std::string::npos) << "the position has its own fields";
  }
}

TEST(JsonErrors, DataErrorsCarryTheJsonPath) {
  const testing::TempDir dir("loci-json-errors-data");
  const std::string scene = dir.write("scene.json", R"({"objects": [{"id": "A"}, {"id": "B", "base": true}],
      "observations": [{"relation": "On", "args": ["A", "B"], "p": 1.5}]})");
  for (const std::string& command : {"scene " + scene, "perceive " + scene}) {
    const auto e = jsonError(command, 1);
    EXPECT_EQ(e.value("kind", ""), "data") << command;
    EXPECT_EQ(e.value("path", ""), "/observations/0/p") << command;
    EXPECT_NE(e.value("message", "").find("outside [0, 1]"), std::string::npos) << command;
  }
  const std::string problem = dir.write("problem.json", R"({"rooms": 3})");
  const auto e = jsonError("search plan " + problem, 1);
  EXPECT_EQ(e.value("kind", ""), "data");
  EXPECT_EQ(e.value("file", ""), problem);
  EXPECT_TRUE(e.contains("path"));
}

TEST(JsonErrors, FormatAndInconsistentEvidenceErrors) {
  const testing::TempDir dir("loci-json-errors-format");
  const std::string uai = dir.write("bad.uai", "MARKOV\n2\n2 2\n1\n2 0 7\n");
  const auto f = jsonError("infer " + uai, 1);
  EXPECT_EQ(f.value("kind", ""), "format");
  EXPECT_EQ(f.value("file", ""), uai);
  EXPECT_EQ(f.value("line", 0), 5);
  EXPECT_TRUE(f.contains("column"));
  const std::string yaml = dir.write("bad.yaml", "connectivity:\n  hallway: {garage: 1}\n");
  const auto k = jsonError("kb --kb " + kSrc + "/kb/default/conceptual-map.yaml " + yaml, 1);
  EXPECT_EQ(k.value("kind", ""), "format");
  EXPECT_EQ(k.value("line", 0), 2);
  EXPECT_EQ(k.value("path", ""), "connectivity/hallway/garage");
  const std::string hard = dir.write("hard.uai", "MARKOV\n1\n2\n1\n1 0\n2\n1 0\n");
  for (const std::string method : {"jt", "brute"}) {
    const auto i = jsonError("infer " + hard + " --evidence 0=1 --method " + method, 1);
    EXPECT_EQ(i.value("kind", ""), "inconsistent_evidence") << method;
  }
}

}  // namespace
}  // namespace loci
