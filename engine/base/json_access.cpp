#include "engine/base/json_access.h"

#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci::json_access {

void Node::fail(const std::string& what) const { throw DataError(path(), what); }

void Node::expected(const std::string& what) const {
  fail("expected " + what + ", got " + std::string(j_->type_name()));
}

void Node::requireObject() const {
  if (!j_->is_object()) expected("an object");
}

void Node::requireArray() const {
  if (!j_->is_array()) expected("an array");
}

Node Node::operator[](const std::string& key) const {
  std::optional<Node> m = find(key);
  if (!m) throw DataError(path_ + "/" + key, "required member missing");
  return *m;
}

std::optional<Node> Node::find(const std::string& key) const {
  requireObject();
  const auto it = j_->find(key);
  if (it == j_->end()) return std::nullopt;
  return Node(*it, path_ + "/" + key);
}

void Node::allowKeys(const std::set<std::string>& allowed) const {
  requireObject();
  for (const auto& [k, v] : j_->items())
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw DataError(path_ + "/" + k, "unknown key '" + k + "' (expected one of: " + list + ")");
    }
}

std::vector<std::pair<std::string, Node>> Node::members() const {
  requireObject();
  std::vector<std::pair<std::string, Node>> out;
  for (const auto& [k, v] : j_->items()) out.emplace_back(k, Node(v, path_ + "/" + k));
  return out;
}

std::vector<Node> Node::elements() const {
  requireArray();
  std::vector<Node> out;
  for (std::size_t i = 0; i < j_->size(); ++i) out.push_back(Node((*j_)[i], path_ + "/" + std::to_string(i)));
  return out;
}

std::vector<Node> Node::elements(std::size_t n) const {
  std::vector<Node> out = elements();
  if (out.size() != n)
    fail("expected " + std::to_string(n) + " values, got " + std::to_string(out.size()));
  return out;
}

double Node::number() const {
  if (!j_->is_number()) expected("a number");
  const double v = j_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double Node::probability() const {
  const double v = number();
  if (v < 0 || v > 1) fail("probability " + std::to_string(v) + " is outside [0, 1]");
  return v;
}

std::size_t Node::count() const {
  if (!j_->is_number()) expected("a whole number");
  const double v = j_->get<double>();
  if (!std::isfinite(v) || v != std::floor(v)) fail("expected a whole number");
  if ((j_->is_number_integer() && !j_->is_number_unsigned() && j_->get<std::int64_t>() < 0) || v < 0)
    fail("negative count");
  if (j_->is_number_unsigned()) return static_cast<std::size_t>(j_->get<std::uint64_t>());
  if (v >= static_cast<double>(std::numeric_limits<std::size_t>::max())) fail("count too large");
  return static_cast<std::size_t>(v);
}

std::uint32_t Node::id() const {
  if (!j_->is_number_integer()) expected("an integer id");
  if (!j_->is_number_unsigned() && j_->get<std::int64_t>() < 0) fail("ids must be >= 0");
  const auto v = j_->get<std::uint64_t>();
  if (v > std::numeric_limits<std::uint32_t>::max()) fail("id too large");
  return static_cast<std::uint32_t>(v);
}

std::string Node::string() const {
  if (!j_->is_string()) expected("a string");
  std::string s = j_->get<std::string>();
  if (s.empty()) fail("expected a non-empty string");
  return s;
}

bool Node::boolean() const {
  if (!j_->is_boolean()) expected("true or false");
  return j_->get<bool>();
}

}  // namespace loci::json_access
