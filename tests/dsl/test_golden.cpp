// Golden error messages: each tests/dsl/golden/NAME.loci must fail parsing or the
// semantic pass with exactly the text of NAME.expected (written by hand as the
// intended message: position, message, the offending line and a caret).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"

namespace loci::dsl {
namespace {

std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Golden, EveryErrorKindHasItsExactMessage) {
  const std::filesystem::path dir = std::filesystem::path(LOCI_SOURCE_DIR) / "tests/dsl/golden";
  std::size_t cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".loci") continue;
    ++cases;
    const std::string name = entry.path().filename().string();
    auto expectedPath = entry.path();
    expectedPath.replace_extension(".expected");
    ASSERT_TRUE(std::filesystem::exists(expectedPath)) << name;
    std::string expected = readAll(expectedPath);
    while (!expected.empty() && expected.back() == '\n') expected.pop_back();
    try {
      checkModel(parseModel(readAll(entry.path()), name));
      ADD_FAILURE() << name << ": no error";
    } catch (const ModelError& e) {
      EXPECT_EQ(std::string(e.what()), expected) << name;
    }
  }
  EXPECT_GE(cases, 12u);
}

}  // namespace
}  // namespace loci::dsl
