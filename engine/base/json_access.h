// Small checked accessors for reading JSON documents: each failure is a DataError naming
// the JSON path. Shared by the instance, floor-plan and sensor readers.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/base/error.h"

namespace loci::json_access {

using Json = nlohmann::json;

std::string at(const std::string& path, const std::string& key);
std::string at(const std::string& path, std::size_t index);
const Json& member(const Json& obj, const std::string& path, const std::string& key);  // required
const Json* optionalMember(const Json& obj, const std::string& key);
void requireObject(const Json& j, const std::string& path);
void requireArray(const Json& j, const std::string& path);
// Rejects keys outside `allowed` (typos are errors, not silently ignored).
void allowKeys(const Json& obj, const std::string& path, const std::set<std::string>& allowed);
double number(const Json& j, const std::string& path);
double probability(const Json& j, const std::string& path);  // in [0, 1]
std::size_t count(const Json& j, const std::string& path);   // a non-negative integer
std::uint32_t id(const Json& j, const std::string& path);    // a non-negative 32-bit integer
std::string string(const Json& j, const std::string& path);  // non-empty
bool boolean(const Json& j, const std::string& path);
// The optional "edges" member of `obj`: pairs [a, b] of two different ids that
// `known(id)` accepts; errors name /edges/i (/edges/i/0 for an unknown id).
template <class Known>
std::vector<std::pair<std::uint32_t, std::uint32_t>> placeEdges(const Json& obj, Known&& known);

template <class Known>
std::vector<std::pair<std::uint32_t, std::uint32_t>> placeEdges(const Json& obj, Known&& known) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  const Json* es = optionalMember(obj, "edges");
  if (!es) return out;
  requireArray(*es, "/edges");
  for (std::size_t i = 0; i < es->size(); ++i) {
    const std::string p = at("/edges", i);
    const Json& e = (*es)[i];
    if (!e.is_array() || e.size() != 2) throw DataError(p, "an edge is a pair of place ids [a, b]");
    const std::uint32_t a = id(e[0], at(p, 0)), b = id(e[1], at(p, 1));
    if (!known(a)) throw DataError(at(p, 0), "unknown place " + std::to_string(a));
    if (!known(b)) throw DataError(at(p, 1), "unknown place " + std::to_string(b));
    if (a == b) throw DataError(p, "an edge needs two different places");
    out.emplace_back(a, b);
  }
  return out;
}

}  // namespace loci::json_access
