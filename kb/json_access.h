// Small checked accessors for reading JSON documents: each failure is a DataError naming
// the JSON path. Shared by the instance, floor-plan and sensor readers.
#pragma once

#include <nlohmann/json.hpp>

#include <set>
#include <string>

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

}  // namespace loci::json_access
