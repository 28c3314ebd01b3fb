// readRegularFile (engine/base/input_file.h) and the YAML structure check
// (engine/base/yaml_structure.h) that every reader of files and YAML goes through.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/base/input_file.h"
#include "engine/base/yaml_structure.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

std::string reasonFor(const std::string& path, std::size_t maxBytes) {
  try {
    readRegularFile(path, maxBytes, "test file");
  } catch (const FileError& e) {
    EXPECT_EQ(e.file(), path);
    return e.reason();
  }
  return "";
}

TEST(InputFile, ReadsARegularFileWithinItsLimit) {
  const testing::TempDir dir("loci-input-file");
  const std::string text = std::string("a\0b\n", 4) + std::string(10000, 'x');
  const std::string p = dir.write("f.txt", text);
  EXPECT_EQ(readRegularFile(p, text.size(), "test file"), text);
  EXPECT_EQ(reasonFor(p, text.size() - 1),
            "it has " + std::to_string(text.size()) + " bytes, more than the limit of " + std::to_string(text.size() - 1));
  EXPECT_EQ(readRegularFile(dir.write("empty.txt", ""), 0, "test file"), "");
}

TEST(InputFile, RefusesWhatIsNotARegularFile) {
  const testing::TempDir dir("loci-input-file-kinds");
  EXPECT_EQ(reasonFor(dir.path().string(), 100), "it is a directory, not a regular file");
  EXPECT_EQ(reasonFor("/dev/zero", 100), "it is not a regular file (a device, pipe or socket)");
  EXPECT_EQ(reasonFor((dir.path() / "missing").string(), 100), "no such file");
}

std::optional<YamlProblem> problem(const std::string& text, YamlLimits limits = {}) {
  return findYamlStructureProblem(text, limits);
}

TEST(YamlStructure, ACycleThroughAnAliasIsFoundWithItsLineAndPath) {
  for (const auto& [text, line, path] : std::vector<std::tuple<std::string, std::size_t, std::string>>{
           {"a: &c {k: *c}", 1, "a/k"},
           {"x: &c {<<: *c}", 1, "x/<<"},
           {"a: &c [1, *c]", 1, "a/1"},
           {"top: 1\nrooms: &r\n  office:\n    - 0\n    - *r\n", 5, "rooms/office/1"},
           {"&root {a: *root}", 1, "a"},
       }) {
    const auto p = problem(text);
    ASSERT_TRUE(p) << text;
    EXPECT_EQ(p->line, line) << text;
    EXPECT_EQ(p->path, path) << text;
    EXPECT_NE(p->message.find("cycle"), std::string::npos);
  }
}

TEST(YamlStructure, SharedAliasesAreFineUntilTheirExpansionIsTooLarge) {
  EXPECT_FALSE(problem("base: &b {x: 1, y: [1, 2]}\none: *b\ntwo: {<<: *b}\nagain: &b [3]\nthree: *b\n"));
  // Ten aliases of ten aliases ...: each level multiplies the expanded size by ten.
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 5; ++i) {
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *l" : "*l") + std::to_string(i - 1);
    text += "]\n";
  }
  YamlLimits limits;
  limits.maxNodes = 2000000;  // the six levels expand to 1234566 nodes, with 6 keys and the root
  EXPECT_FALSE(problem(text, limits));
  limits.maxNodes = 1000000;
  const auto p = problem(text, limits);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->line, 6u);
  EXPECT_EQ(p->path.substr(0, 3), "l5/");
}

TEST(YamlStructure, NestingPastTheLimitIsFound) {
  YamlLimits limits;
  limits.maxDepth = 3;
  EXPECT_FALSE(problem("a: {b: [1]}", limits));
  const auto p = problem("a: {b: [[1]]}", limits);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->path, "a/b/0");  // the inner sequence, the fourth level
  EXPECT_FALSE(problem("a: [1, 2", limits));  // a syntax error is the loader's to report
}

}  // namespace
}  // namespace loci
