// The checked JSON access layer: every failure is a DataError naming the JSON path of the
// offending value, and a reader can name its file without losing the path.
#include "engine/base/json_access.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "engine/base/error.h"

namespace loci::json_access {
namespace {

const Json kDoc = Json::parse(R"({"a": {"n": -3, "f": 2.5, "s": "", "list": [1, 2]}, "b": [{"id": 4294967296}]})");

// The path and message of the DataError `read` throws, "(no error)" when it throws none.
std::pair<std::string, std::string> failure(const std::function<void(const Node&)>& read) {
  try {
    read(Node(kDoc));
  } catch (const DataError& e) {
    return {e.path(), e.what()};
  }
  return {"(no error)", ""};
}

TEST(JsonAccess, FailuresNameThePath) {
  EXPECT_EQ(failure([](const Node& d) { d["a"]["missing"]; }).first, "/a/missing");
  EXPECT_EQ(failure([](const Node& d) { d["a"]["n"].count(); }).first, "/a/n");
  EXPECT_EQ(failure([](const Node& d) { d["a"]["f"].count(); }).first, "/a/f");
  EXPECT_EQ(failure([](const Node& d) { d["a"]["s"].string(); }).first, "/a/s");
  EXPECT_EQ(failure([](const Node& d) { d["a"]["list"].elements(3); }).first, "/a/list");
  EXPECT_EQ(failure([](const Node& d) { d["a"]["list"].elements()[1].boolean(); }).first, "/a/list/1");
  EXPECT_EQ(failure([](const Node& d) { d["b"].elements()[0]["id"].id(); }).first, "/b/0/id");
  EXPECT_EQ(failure([](const Node& d) { d["b"]["x"]; }).first, "/b");
  EXPECT_EQ(failure([](const Node& d) { d.allowKeys({"a"}); }).first, "/b");
  EXPECT_EQ(failure([](const Node& d) { d.elements(); }).first, "/");  // the root
  EXPECT_EQ(failure([](const Node& d) { d["a"]["f"].probability(); }).first, "/a/f");
  EXPECT_EQ(failure([](const Node& d) { d["a"]["list"].elements()[0].probability(); }).first, "(no error)");
  // Type errors say what was found.
  EXPECT_NE(failure([](const Node& d) { d["a"]["list"].number(); }).second.find("expected a number, got array"),
            std::string::npos);
  EXPECT_NE(failure([](const Node& d) { d.allowKeys({"a"}); }).second.find("expected one of: a"), std::string::npos);
}

TEST(JsonAccess, ValuesAndOptionalMembers) {
  const Node d(kDoc);
  EXPECT_EQ(d["a"]["list"].elements(2)[1].count(), 2u);
  EXPECT_DOUBLE_EQ(d["a"]["f"].number(), 2.5);
  EXPECT_FALSE(d["a"].find("missing").has_value());
  EXPECT_EQ(d["a"].find("n")->path(), "/a/n");
  ASSERT_EQ(d["a"].members().size(), 4u);
  EXPECT_EQ(d["a"].members()[0].second.path(), "/a/f");  // keys in sorted order
}

TEST(JsonAccess, NamingTheFileKeepsThePath) {
  const DataError e = DataError("/a/n", "negative count").inFile("doc.json");
  EXPECT_EQ(e.path(), "/a/n");
  EXPECT_EQ(e.file(), "doc.json");
  EXPECT_EQ(e.detail(), "negative count");
  EXPECT_EQ(std::string(e.what()), "doc.json: /a/n: negative count");
}

}  // namespace
}  // namespace loci::json_access
