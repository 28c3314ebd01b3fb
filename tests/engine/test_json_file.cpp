#include "engine/base/json_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "engine/base/error.h"
#include "engine/base/input_file.h"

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

// nlohmann keeps the last of repeated keys; every reader's document is refused instead,
// at the repeated key's path, at any depth and inside arrays.
TEST(JsonFile, AKeyGivenTwiceInOneObjectIsADataErrorAtItsPath) {
  const auto duplicate = [](const std::string& text) -> std::string {
    try {
      parseJsonText(text, "doc.json", "test document");
    } catch (const DataError& e) {
      EXPECT_EQ(e.file(), "doc.json");
      return e.path();
    }
    return "";
  };
  EXPECT_EQ(duplicate(R"({"a": 1, "a": 2})"), "/a");
  EXPECT_EQ(duplicate(R"({"objects": [{"id": 1}, {"id": 2, "pose": [0, [1]], "id": 3}]})"), "/objects/1/id");
  EXPECT_EQ(duplicate(R"([[1, 2], {"x/y": {"k": 0, "k": 1}}])"), "/1/x~1y/k");
  // The same key in different objects, and keys in the order a reader gets them, are fine.
  EXPECT_EQ(duplicate(R"({"a": {"k": 1}, "b": {"k": 2}, "c": [{"k": 1}, {"k": 2}]})"), "");
  EXPECT_EQ(parseJsonText(R"({"b": 1, "a": [1, {"b": 2}]})", "doc.json", "test document")["a"][1]["b"], 2);
}

// A number too large for a double is a syntax error at its line, not an internal error
// (nlohmann reports it as out_of_range, without a position).
TEST(JsonFile, ANumberOutOfRangeIsAFormatErrorAtItsLine) {
  try {
    parseJsonText("{\n  \"a\": [1,\n 1e400]\n}", "doc.json", "test document");
    FAIL() << "expected FormatError";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), 3u) << e.what();
    EXPECT_NE(std::string(e.what()).find("doc.json:3: test document is not valid JSON"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1e400"), std::string::npos) << e.what();
  }
}

// A file past the byte limit is refused before it is read, naming the file, the size and
// the flag; the limit is a parameter, and the process default can be raised.
TEST(JsonFile, AFilePastTheByteLimitIsRefusedBeforeReadingNamingTheFile) {
  const std::string path = "/tmp/loci-json-limit-" + std::to_string(::getpid()) + ".json";
  std::ofstream(path) << "{\"a\": [" << std::string(100, '1') << "]}";
  const auto refusal = [&](const JsonLimits& limits) -> std::string {
    try {
      readJsonFile(path, "test file", limits);
    } catch (const FileError& e) {
      return e.what();
    }
    return "";
  };
  const std::string message = refusal(JsonLimits{50});
  EXPECT_NE(message.find(path + ":0: cannot read test file: it has 109 bytes, more than the limit of 50"),
            std::string::npos) << message;
  EXPECT_NE(message.find("--max-json-bytes"), std::string::npos) << message;
  EXPECT_EQ(refusal(JsonLimits{109}), "");
  EXPECT_EQ(refusal(JsonLimits{}), "");
  const JsonLimits saved = defaultJsonLimits();
  setDefaultJsonLimits(JsonLimits{10});
  EXPECT_THROW(readJsonFile(path, "test file"), FileError);
  setDefaultJsonLimits(saved);
  EXPECT_EQ(readJsonFile(path, "test file")["a"].size(), 1u);
  std::remove(path.c_str());
  // A directory is not read as a document.
  EXPECT_THROW(readJsonFile("/tmp", "test file"), FileError);
}

}  // namespace
}  // namespace loci
