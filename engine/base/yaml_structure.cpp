#include "engine/base/yaml_structure.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <map>
#include <sstream>
#include <vector>

namespace loci {

namespace {

// Follows the parser's events: the open containers, and for every anchor its size once
// expanded and whether it is still open (an alias to an open anchor is a cycle).
class StructureCheck : public YAML::EventHandler {
 public:
  explicit StructureCheck(const YamlLimits& limits) : limits_(limits) {}

  struct Found {
    YamlProblem problem;
  };

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, ""); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    leaf(mark, anchor, value);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = anchors_.find(anchor);
    if (it != anchors_.end() && it->second.open)
      fail(mark, "an alias refers to a node that contains it (a cycle through an anchor)");
    add(mark, it == anchors_.end() ? 1 : it->second.size);
    child("");
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Container {
    bool isMap = false;
    YAML::anchor_t anchor = 0;
    std::size_t before = 0;  // nodes_ when it opened
    std::size_t items = 0;   // children so far (keys and values for a mapping)
    std::string key;         // a mapping: the last key
  };
  struct Anchor {
    std::size_t size = 1;
    bool open = false;
  };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    throw Found{{mark.line >= 0 ? static_cast<std::size_t>(mark.line) + 1 : 0, path(), message}};
  }
  // The path of the child about to be added to the innermost container.
  std::string path() const {
    std::string p;
    for (const Container& c : stack_) {
      if (c.isMap && c.items % 2 == 0) break;  // at a key: the mapping is the place
      p += (p.empty() ? "" : "/") + (c.isMap ? c.key : std::to_string(c.items));
    }
    return p;
  }
  void add(const YAML::Mark& mark, std::size_t n) {
    if (__builtin_add_overflow(nodes_, n, &nodes_) || nodes_ > limits_.maxNodes)
      fail(mark, "more than the limit of " + std::to_string(limits_.maxNodes) +
                     " nodes with aliases expanded (YamlLimits::maxNodes)");
  }
  void child(const std::string& scalar) {
    if (stack_.empty()) return;
    Container& c = stack_.back();
    if (c.isMap && c.items % 2 == 0) c.key = scalar;
    ++c.items;
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string& value) {
    add(mark, 1);
    if (anchor) anchors_[anchor] = Anchor{1, false};
    child(value);
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool isMap) {
    if (stack_.size() >= limits_.maxDepth)
      fail(mark, "nested deeper than the limit of " + std::to_string(limits_.maxDepth) + " levels (YamlLimits::maxDepth)");
    add(mark, 1);
    if (anchor) anchors_[anchor] = Anchor{1, true};
    stack_.push_back(Container{isMap, anchor, nodes_ - 1, 0, ""});
  }
  void close() {
    const Container c = stack_.back();
    stack_.pop_back();
    if (c.anchor) anchors_[c.anchor] = Anchor{nodes_ - c.before, false};
    child("");
  }

  const YamlLimits& limits_;
  std::vector<Container> stack_;
  std::map<YAML::anchor_t, Anchor> anchors_;
  std::size_t nodes_ = 0;
};

}  // namespace

std::optional<YamlProblem> findYamlStructureProblem(const std::string& text, const YamlLimits& limits) {
  std::istringstream in(text);
  StructureCheck check(limits);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(check)) {
    }
  } catch (const StructureCheck::Found& f) {
    return f.problem;
  } catch (const YAML::Exception&) {
    return std::nullopt;  // a syntax error: the loader reports it
  }
  return std::nullopt;
}

}  // namespace loci
