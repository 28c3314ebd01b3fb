#include "engine/base/json_access.h"

#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci::json_access {

std::string at(const std::string& path, const std::string& key) { return path + "/" + key; }
std::string at(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

const Json& member(const Json& obj, const std::string& path, const std::string& key) {
  requireObject(obj, path);
  const auto it = obj.find(key);
  if (it == obj.end()) throw DataError(path.empty() ? "/" : path, "missing '" + key + "'");
  return *it;
}

const Json* optionalMember(const Json& obj, const std::string& key) {
  if (!obj.is_object()) return nullptr;
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

void requireObject(const Json& j, const std::string& path) {
  if (!j.is_object()) throw DataError(path.empty() ? "/" : path, "expected an object");
}

void requireArray(const Json& j, const std::string& path) {
  if (!j.is_array()) throw DataError(path.empty() ? "/" : path, "expected an array");
}

void allowKeys(const Json& obj, const std::string& path, const std::set<std::string>& allowed) {
  requireObject(obj, path);
  for (const auto& [k, v] : obj.items())
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw DataError(at(path, k), "unknown key (expected one of: " + list + ")");
    }
}

double number(const Json& j, const std::string& path) {
  if (!j.is_number()) throw DataError(path, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw DataError(path, "expected a finite number");
  return v;
}

double probability(const Json& j, const std::string& path) {
  const double v = number(j, path);
  if (v < 0 || v > 1) throw DataError(path, "probability " + std::to_string(v) + " is outside [0, 1]");
  return v;
}

std::size_t count(const Json& j, const std::string& path) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (v != std::floor(v)) throw DataError(path, "expected a whole number");
  }
  if (!j.is_number()) throw DataError(path, "expected a whole number");
  if (j.is_number_integer() && !j.is_number_unsigned() && j.get<std::int64_t>() < 0)
    throw DataError(path, "negative count");
  if (j.get<double>() < 0) throw DataError(path, "negative count");
  return static_cast<std::size_t>(j.get<double>());
}

std::uint32_t id(const Json& j, const std::string& path) {
  if (!j.is_number_integer()) throw DataError(path, "expected an integer id");
  if (!j.is_number_unsigned() && j.get<std::int64_t>() < 0) throw DataError(path, "ids must be >= 0");
  const auto v = j.get<std::uint64_t>();
  if (v > std::numeric_limits<std::uint32_t>::max()) throw DataError(path, "id too large");
  return static_cast<std::uint32_t>(v);
}

std::string string(const Json& j, const std::string& path) {
  if (!j.is_string() || j.get<std::string>().empty()) throw DataError(path, "expected a non-empty string");
  return j.get<std::string>();
}

bool boolean(const Json& j, const std::string& path) {
  if (!j.is_boolean()) throw DataError(path, "expected true or false");
  return j.get<bool>();
}

}  // namespace loci::json_access
