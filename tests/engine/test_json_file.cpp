#include "engine/base/json_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "engine/base/error.h"

namespace loci {
namespace {

TEST(JsonFile, NamesTheFileAndTheLineOfASyntaxError) {
  const std::string path = "/tmp/loci-json-file-" + std::to_string(::getpid()) + ".json";
  std::ofstream(path) << "{\n  \"a\": 1,\n  \"b\": [1, 2,, 3]\n}\n";
  try {
    readJsonFile(path, "test file");
    FAIL() << "expected FormatError";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), 3u) << e.what();
    EXPECT_NE(std::string(e.what()).find(path + ":3: test file is not valid JSON"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "{\"a\": [1, 2]}";
  EXPECT_EQ(readJsonFile(path, "test file")["a"][1], 2);
  std::remove(path.c_str());
  EXPECT_THROW(readJsonFile(path, "test file"), FormatError);
}

}  // namespace
}  // namespace loci
