#include "kb/default/default_knowledge_reader.h"

#include <cmath>
#include <set>

#include "kb/yaml/knowledge_error.h"

namespace loci {

namespace {

using Node = LayeredYaml::Node;
using Kind = LayeredYaml::Kind;

[[noreturn]] void fail(const Node& n, const std::string& what) {
  throw KnowledgeError(n.origin.file, n.origin.line, n.origin.yamlPath, what);
}

// `inner` is a part of the leaf's value (a row entry, a sub-key); for the value itself
// (sub empty) the leaf's own line is the one to name.
[[noreturn]] void failAt(const Node& n, const YAML::Node& inner, const std::string& sub, const std::string& what) {
  const std::size_t line = inner && !sub.empty() ? Node::lineOf(inner) : n.origin.line;
  throw KnowledgeError(n.origin.file, line, n.origin.yamlPath + (sub.empty() ? "" : "/" + sub), what);
}

const Node& requireMap(const Node& n) {
  if (n.kind != Kind::Map) fail(n, "expected a mapping");
  return n;
}

void allowKeys(const Node& n, const std::set<std::string>& keys) {
  for (const Node& c : n.children)
    if (!keys.count(c.key)) {
      std::string list;
      for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
      fail(c, "unknown key '" + c.key + "' (expected one of: " + list + ")");
    }
}

double scalarNumber(const Node& n, const YAML::Node& y, const std::string& sub) {
  if (!y || !y.IsScalar()) failAt(n, y, sub, "expected a number");
  try {
    const double v = y.as<double>();
    if (!std::isfinite(v)) failAt(n, y, sub, "expected a finite number");
    return v;
  } catch (const YAML::BadConversion&) {
    failAt(n, y, sub, "expected a number, got '" + y.Scalar() + "'");
  }
}

double number(const Node& n) {
  if (n.kind != Kind::Leaf) fail(n, "expected a number");
  return scalarNumber(n, n.value, "");
}

double probability(const Node& n, bool allowOne) {
  const double p = number(n);
  if (p < 0 || p > 1 || (!allowOne && p == 1))
    fail(n, "probability " + std::to_string(p) + " is outside " + (allowOne ? "[0, 1]" : "[0, 1)"));
  return p;
}

std::vector<std::string> names(const Node& n, const std::string& what) {
  if (n.kind != Kind::NameList) fail(n, "expected a list of " + what);
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const Node& c : n.children) {
    if (!c.value.IsScalar() || c.value.Scalar().empty()) fail(c, "expected a name");
    const std::string s = c.value.Scalar();
    if (s.find('/') != std::string::npos) fail(c, "names may not contain '/'");
    if (!seen.insert(s).second) fail(c, "'" + s + "' is listed twice");
    out.push_back(s);
  }
  if (out.empty()) fail(n, "the list of " + what + " is empty");
  return out;
}

std::size_t category(const std::vector<std::string>& cats, const Node& n, const std::string& name) {
  for (std::size_t i = 0; i < cats.size(); ++i)
    if (cats[i] == name) return i;
  fail(n, "unknown room category '" + name + "'");
}

// A distribution row over `values`: a list of probabilities, "uniform", or
// {mode: value, p: x} (x on the mode, the rest shared equally by the other values).
std::vector<double> row(const Node& n, const std::vector<std::string>& values) {
  const std::size_t k = values.size();
  const YAML::Node& y = n.value;
  if (n.kind != Kind::Leaf) fail(n, "expected a distribution row");
  if (y.IsScalar() && y.Scalar() == "uniform") return std::vector<double>(k, 1.0 / static_cast<double>(k));
  if (y.IsSequence()) {
    if (y.size() != k)
      fail(n, "row has " + std::to_string(y.size()) + " entries, the property has " + std::to_string(k) + " values");
    std::vector<double> r;
    double s = 0;
    for (std::size_t i = 0; i < k; ++i) {
      const double x = scalarNumber(n, y[i], std::to_string(i));
      if (x < 0 || x > 1) failAt(n, y[i], std::to_string(i), "probability " + std::to_string(x) + " is outside [0, 1]");
      r.push_back(x);
      s += x;
    }
    if (std::abs(s - 1) > DefaultKnowledgeReader::kRowTolerance)
      fail(n, "row sums to " + std::to_string(s) + ", not 1");
    for (double& x : r) x /= s;
    return r;
  }
  if (y.IsMap()) {
    for (const auto& kv : y) {
      const std::string key = kv.first.Scalar();
      if (key != "mode" && key != "p") failAt(n, kv.first, key, "unknown key '" + key + "' (expected mode, p)");
    }
    if (!y["mode"] || !y["p"]) fail(n, "a mode row needs both 'mode' and 'p'");
    const std::string mode = y["mode"].Scalar();
    std::size_t m = k;
    for (std::size_t i = 0; i < k; ++i)
      if (values[i] == mode) m = i;
    if (m == k) failAt(n, y["mode"], "mode", "unknown value '" + mode + "'");
    const double p = scalarNumber(n, y["p"], "p");
    if (p < 0 || p > 1) failAt(n, y["p"], "p", "probability " + std::to_string(p) + " is outside [0, 1]");
    if (k == 1 && p != 1) failAt(n, y["p"], "p", "a one-valued property needs p = 1");
    std::vector<double> r(k, k > 1 ? (1 - p) / static_cast<double>(k - 1) : 0.0);
    r[m] = p;
    return r;
  }
  fail(n, "expected a list of probabilities, 'uniform' or {mode: value, p: x}");
}

std::vector<double> readConnectivity(const Node* conn, const std::vector<std::string>& cats, double& dflt) {
  const std::size_t n = cats.size();
  dflt = 1.0;
  std::vector<double> table(n * n, -1.0);
  std::vector<const Node*> src(n * n, nullptr);
  if (conn) {
    requireMap(*conn);
    if (const Node* d = conn->child("default")) {
      dflt = number(*d);
      if (dflt < 0) fail(*d, "potential must be >= 0");
    }
    for (const Node& a : conn->children) {
      if (a.key == "default") continue;
      const std::size_t ia = category(cats, a, a.key);
      requireMap(a);
      for (const Node& b : a.children) {
        const std::size_t ib = category(cats, b, b.key);
        const double v = number(b);
        if (v < 0) fail(b, "potential must be >= 0");
        // The pair may be written either way round; the later file wins, and one file
        // giving two different values is an error.
        for (std::size_t idx : {ia * n + ib, ib * n + ia}) {
          if (src[idx] && src[idx] != &b) {
            if (src[idx]->origin.layer == b.origin.layer && table[idx] != v)
              fail(b, "pair listed twice with different potentials (also at " + src[idx]->origin.yamlPath + ")");
            if (src[idx]->origin.layer > b.origin.layer) continue;
          }
          table[idx] = v;
          src[idx] = &b;
        }
      }
    }
  }
  for (double& v : table)
    if (v < 0) v = dflt;
  return table;
}

PropertyModel readProperty(const Node& p, const std::vector<std::string>& cats) {
  requireMap(p);
  allowKeys(p, {"values", "default", "given"});
  const Node* vals = p.child("values");
  if (!vals) fail(p, "property needs 'values'");
  const std::vector<std::string> values = names(*vals, "values");
  std::optional<std::vector<double>> dflt;
  if (const Node* d = p.child("default")) dflt = row(*d, values);
  std::vector<std::optional<std::vector<double>>> rows(cats.size());
  const Node* given = p.child("given");
  if (given) {
    requireMap(*given);
    for (const Node& c : given->children) rows[category(cats, c, c.key)] = row(c, values);
  }
  std::vector<std::vector<double>> out;
  for (std::size_t c = 0; c < cats.size(); ++c) {
    if (rows[c]) out.push_back(*rows[c]);
    else if (dflt) out.push_back(*dflt);
    else fail(given ? *given : p, "no row for category '" + cats[c] + "' and no default");
  }
  return PropertyModel(p.key, values, std::move(out));
}

ExpectedCount readExpected(const Node& n) {
  if (n.kind != Kind::Leaf) fail(n, "expected a presence probability or {expected_count: x}");
  const YAML::Node& y = n.value;
  if (y.IsScalar()) {
    const double p = probability(n, false);
    return ExpectedCount::fromPresence(p);
  }
  if (!y.IsMap() || y.size() != 1) fail(n, "expected a presence probability, {presence: p} or {expected_count: x}");
  const auto kv = *y.begin();
  const std::string key = kv.first.Scalar();
  const double v = scalarNumber(n, kv.second, key);
  if (key == "presence") {
    if (v < 0 || v >= 1) failAt(n, kv.second, key, "probability " + std::to_string(v) + " is outside [0, 1)");
    return ExpectedCount::fromPresence(v);
  }
  if (key == "expected_count") {
    if (v < 0) failAt(n, kv.second, key, "negative count " + std::to_string(v));
    return ExpectedCount::explicitCount(v);
  }
  failAt(n, kv.first, key, "unknown key '" + key + "' (expected presence or expected_count)");
}

std::vector<ObjectClassModel> readObjects(const Node* objs, const std::vector<std::string>& cats) {
  std::vector<ObjectClassModel> out;
  if (!objs) return out;
  requireMap(*objs);
  allowKeys(*objs, {"default_presence", "classes"});
  std::optional<ExpectedCount> dflt;
  if (const Node* d = objs->child("default_presence")) dflt = ExpectedCount::fromPresence(probability(*d, false));
  const Node* classes = objs->child("classes");
  if (!classes) return out;
  requireMap(*classes);
  for (const Node& cls : classes->children) {
    requireMap(cls);
    allowKeys(cls, {"search_cost", "given"});
    std::optional<double> cost;
    if (const Node* sc = cls.child("search_cost")) {
      cost = number(*sc);
      if (*cost < 0) fail(*sc, "search cost must be >= 0");
    }
    std::vector<std::optional<ExpectedCount>> per(cats.size());
    const Node* given = cls.child("given");
    if (given) {
      requireMap(*given);
      for (const Node& c : given->children) per[category(cats, c, c.key)] = readExpected(c);
    }
    std::vector<ExpectedCount> full;
    for (std::size_t c = 0; c < cats.size(); ++c) {
      if (per[c]) full.push_back(*per[c]);
      else if (dflt) full.push_back(*dflt);
      else fail(given ? *given : cls, "no entry for category '" + cats[c] + "' and no objects/default_presence");
    }
    out.emplace_back(cls.key, std::move(full), cost);
  }
  return out;
}

DetectorModel readDetector(const Node& n, const DetectorModel& base) {
  requireMap(n);
  allowKeys(n, {"true_positive", "true_negative"});
  DetectorModel d = base;
  if (const Node* tp = n.child("true_positive")) d.truePositive = probability(*tp, true);
  if (const Node* tn = n.child("true_negative")) d.trueNegative = probability(*tn, true);
  return d;
}

// A class name under relations: a non-empty key without '/', not the reserved 'default'.
void checkClassName(const Node& n) {
  if (n.key.empty() || n.key.find('/') != std::string::npos) fail(n, "expected an object class name");
  if (n.key == "default") fail(n, "'default' is reserved and cannot name an object class");
}

// relations: {default: {on: p, in: p}, TRAJECTOR: {on: {LANDMARK: p, ...}, in: {...}}}
RelationPriors readRelations(const Node* rel) {
  if (!rel) return {};
  requireMap(*rel);
  double dflt[2] = {0.0, 0.0};
  const char* names[2] = {"on", "in"};
  RelationPriors::Table tables[2];
  for (const Node& t : rel->children) {
    requireMap(t);
    allowKeys(t, {"on", "in"});
    if (t.key == "default") {
      for (int r = 0; r < 2; ++r)
        if (const Node* d = t.child(names[r])) dflt[r] = probability(*d, true);
      continue;
    }
    checkClassName(t);
    for (int r = 0; r < 2; ++r) {
      const Node* landmarks = t.child(names[r]);
      if (!landmarks) continue;
      requireMap(*landmarks);
      for (const Node& l : landmarks->children) {
        checkClassName(l);
        tables[r][{t.key, l.key}] = probability(l, true);
      }
    }
  }
  return RelationPriors(std::move(tables[0]), std::move(tables[1]), dflt[0], dflt[1]);
}

}  // namespace

LayeredYaml::Rules DefaultKnowledgeReader::rules() {
  LayeredYaml::Rules r;
  r.atomic = {"properties/*/default", "properties/*/given/*", "objects/classes/*/given/*"};
  r.nameLists = {"categories", "properties/*/values"};
  return r;
}

DefaultKnowledge DefaultKnowledgeReader::read(const LayeredYaml& layers) {
  const Node& root = layers.root();
  allowKeys(root, {"schema", "categories", "connectivity", "properties", "objects", "detectors", "relations"});
  if (const Node* s = root.child("schema"))
    if (s->kind != Kind::Leaf || !s->value.IsScalar() || s->value.Scalar() != kSchema)
      fail(*s, std::string("unsupported schema (expected ") + kSchema + ")");
  const Node* catsNode = root.child("categories");
  if (!catsNode) {
    const std::string file = layers.files().empty() ? std::string("(no file)") : layers.files().back();
    throw KnowledgeError(file, 0, "categories", "no room categories given");
  }
  const std::vector<std::string> cats = names(*catsNode, "room categories");
  for (const Node& c : catsNode->children)
    if (c.value.Scalar() == "default") fail(c, "'default' is reserved and cannot name a category");

  double connDefault = 1.0;
  std::vector<double> conn = readConnectivity(root.child("connectivity"), cats, connDefault);

  std::vector<PropertyModel> props;
  if (const Node* ps = root.child("properties")) {
    requireMap(*ps);
    for (const Node& p : ps->children) props.push_back(readProperty(p, cats));
  }

  std::vector<ObjectClassModel> objects = readObjects(root.child("objects"), cats);

  DetectorModel dflt;
  std::map<std::string, std::map<std::string, DetectorModel>> byContext;
  const Node* dets = root.child("detectors");
  if (!dets) {
    if (!objects.empty()) fail(root, "object classes are given but no detectors/default");
  } else {
    requireMap(*dets);
    const Node* d = dets->child("default");
    if (!d) fail(*dets, "detectors need a 'default' entry");
    const Node& dn = requireMap(*d);
    if (!dn.child("true_positive") || !dn.child("true_negative"))
      fail(dn, "the default detector needs true_positive and true_negative");
    dflt = readDetector(dn, dflt);
    for (const Node& ctx : dets->children) {
      if (ctx.key == "default") continue;
      requireMap(ctx);
      for (const Node& cls : ctx.children) {
        bool known = false;
        for (const auto& o : objects) known = known || o.name() == cls.key;
        if (!known) fail(cls, "unknown object class '" + cls.key + "'");
        byContext[ctx.key][cls.key] = readDetector(cls, dflt);
      }
    }
  }
  return DefaultKnowledge(cats, std::move(conn), connDefault, std::move(props), std::move(objects), dflt,
                          std::move(byContext), readRelations(root.child("relations")));
}

}  // namespace loci
