#include "engine/io/result_json.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ostream>
#include <sstream>

namespace loci {

namespace {

nlohmann::ordered_json number(double x) {
  if (std::isfinite(x)) return x;
  return nullptr;  // JSON has no infinities
}

std::vector<VarId> shownIds(const FactorGraph& g, const std::vector<VarId>* only) {
  if (only) return *only;
  std::vector<VarId> ids(g.numVariables());
  for (VarId v = 0; v < g.numVariables(); ++v) ids[v] = v;
  return ids;
}

// The members before "marginals" and those after "map": small, built as JSON.
nlohmann::ordered_json head(const InferenceResult& r) {
  nlohmann::ordered_json j;
  j["method"] = r.method;
  j["log_z"] = r.logZ ? number(*r.logZ) : nlohmann::ordered_json(nullptr);
  return j;
}

nlohmann::ordered_json mapScalars(const MapResult& m) {
  nlohmann::ordered_json j;
  j["map_log_probability"] = m.logProbability ? number(*m.logProbability) : nlohmann::ordered_json(nullptr);
  j["map_feasible"] = m.feasible;
  if (m.upperBound) {
    j["map_upper_bound"] = number(*m.upperBound);
    j["map_gap"] = number(*m.gap());
    j["map_certified"] = m.exact;
  }
  return j;
}

nlohmann::ordered_json summary(const InferenceResult& r, const FactorGraph& g) {
  nlohmann::ordered_json j;
  if (!r.underflow.empty()) {
    nlohmann::ordered_json u = nlohmann::ordered_json::object();
    for (const auto& [v, s] : r.underflow) u[g.variable(v).name()].push_back(s);
    j["underflow"] = std::move(u);
  }
  j["converged"] = r.converged();
  j["stop_reason"] = toString(r.stop);
  j["iterations"] = r.iterations;
  j["max_diff"] = number(r.maxDiff);
  if (r.updates > 0) j["updates"] = r.updates;
  if (!r.stages.empty()) {
    nlohmann::ordered_json stages = nlohmann::ordered_json::array();
    for (const RunStage& st : r.stages)
      stages.push_back({{"what", st.what}, {"iterations", st.iterations}, {"max_diff", number(st.maxDiff)},
                        {"stop_reason", toString(st.stop)}});
    j["stages"] = std::move(stages);
  }
  j["seconds"] = r.seconds;
  return j;
}

// Appends x as nlohmann's dump prints a double: the shortest round-trip digits, with
// ".0" on an integral value, null when not finite.
void appendNumber(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  const std::string_view s(buf, static_cast<std::size_t>(res.ptr - buf));
  out += s;
  if (s.find_first_of(".e") == std::string_view::npos) out += ".0";
}

// Appends s as a JSON string, as nlohmann's dump prints it: printable ASCII without
// quotes or backslashes (such as the numbered variables of .fg and .uai files) directly,
// anything else through dump.
void appendString(std::string& out, const std::string& s) {
  auto printable = [](char c) { return c >= 0x20 && c < 0x7f && c != '"' && c != '\\'; };
  if (!std::all_of(s.begin(), s.end(), printable)) {
    out += nlohmann::ordered_json(s).dump();
    return;
  }
  out += '"';
  out += s;
  out += '"';
}

void appendInteger(std::string& out, std::size_t x) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, static_cast<std::size_t>(res.ptr - buf));
}

// `"key": value` lines of a small object at the top level (indent 2), each followed by
// ",\n" (the caller closes the object).
void writeMembers(std::ostream& os, const nlohmann::ordered_json& j) {
  for (const auto& [key, value] : j.items()) {
    std::string v = value.dump(2);
    // Nested lines move in by the member's own indent.
    for (std::size_t p = v.find('\n'); p != std::string::npos; p = v.find('\n', p + 1)) v.insert(p + 1, "  ");
    os << "  " << nlohmann::ordered_json(key).dump() << ": " << v << ",\n";
  }
}

// A large member {name: item} streamed in chunks; `item` appends one value at indent 4.
template <class Item>
void writeObject(std::ostream& os, const char* key, const FactorGraph& g, const std::vector<VarId>& ids,
                 const Item& item) {
  std::string out = std::string("  \"") + key + "\": {";
  bool first = true;
  for (VarId v : ids) {
    if (!item.has(v)) continue;
    out += first ? "\n    " : ",\n    ";
    first = false;
    appendString(out, g.variable(v).name());
    out += ": ";
    item.append(out, v);
    if (out.size() > (1u << 16)) {
      os << out;
      out.clear();
    }
  }
  out += first ? "},\n" : "\n  },\n";
  os << out;
}

struct MarginalItem {
  const InferenceResult& r;
  bool has(VarId v) const { return v < r.marginals.size(); }
  void append(std::string& out, VarId v) const {
    const auto& m = r.marginals[v];
    if (m.empty()) {
      out += "[]";
      return;
    }
    out += "[";
    for (std::size_t s = 0; s < m.size(); ++s) {
      out += s ? ",\n      " : "\n      ";
      appendNumber(out, m[s]);
    }
    out += "\n    ]";
  }
};

struct MapItem {
  const MapResult& m;
  bool has(VarId v) const { return v < m.assignment.size(); }
  void append(std::string& out, VarId v) const { appendInteger(out, m.assignment[v]); }
};

}  // namespace

nlohmann::ordered_json resultToJson(const InferenceResult& r, const FactorGraph& g, const std::vector<VarId>* only) {
  nlohmann::ordered_json j = head(r);
  const std::vector<VarId> ids = shownIds(g, only);
  // Built on the object's storage directly: the ordered object's operator[] scans its
  // keys, which would make this quadratic in the variables (names are unique).
  auto members = [&](auto value, auto has) {
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    auto& storage = o.get_ref<nlohmann::ordered_json::object_t&>();
    storage.reserve(ids.size());
    for (VarId v : ids)
      if (has(v)) storage.Container::emplace_back(g.variable(v).name(), value(v));
    return o;
  };
  j["marginals"] = members([&](VarId v) { return r.marginals[v]; }, [&](VarId v) { return v < r.marginals.size(); });
  if (r.map) {
    j["map"] = members([&](VarId v) { return r.map->assignment[v]; },
                       [&](VarId v) { return v < r.map->assignment.size(); });
    const nlohmann::ordered_json scalars = mapScalars(*r.map);
    for (const auto& [k, v] : scalars.items()) j[k] = v;
  }
  const nlohmann::ordered_json rest = summary(r, g);
  for (const auto& [k, v] : rest.items()) j[k] = v;
  return j;
}

void writeResultJson(std::ostream& os, const InferenceResult& r, const FactorGraph& g, const std::vector<VarId>* only,
                     const std::function<nlohmann::ordered_json()>& tail) {
  const std::vector<VarId> ids = shownIds(g, only);
  os << "{\n";
  writeMembers(os, head(r));
  writeObject(os, "marginals", g, ids, MarginalItem{r});
  if (r.map) {
    writeObject(os, "map", g, ids, MapItem{*r.map});
    writeMembers(os, mapScalars(*r.map));
  }
  nlohmann::ordered_json rest = summary(r, g);
  if (tail) {
    const nlohmann::ordered_json more = tail();
    for (const auto& [k, v] : more.items()) rest[k] = v;
  }
  // The last member ends the object without a comma.
  std::ostringstream last;
  writeMembers(last, rest);
  std::string text = last.str();
  text.resize(text.size() - 2);
  os << text << "\n}\n";
}

}  // namespace loci
