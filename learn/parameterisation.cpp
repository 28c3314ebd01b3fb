#include "learn/parameterisation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "engine/base/error.h"
#include "learn/learning_error.h"

namespace loci::learn {

using dsl::ParamRole;
using dsl::ParamUse;

namespace {

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// P/A/B -> "P/min(A,B)/max(A,B)" for a symmetric prefix P; "" when the path is not one.
std::string symmetricKey(const std::string& path, const std::vector<std::string>& prefixes) {
  for (const auto& p : prefixes) {
    if (path.size() <= p.size() + 1 || path.compare(0, p.size(), p) != 0 || path[p.size()] != '/') continue;
    const std::string rest = path.substr(p.size() + 1);
    const auto slash = rest.find('/');
    if (slash == std::string::npos || rest.find('/', slash + 1) != std::string::npos) continue;
    const std::string a = rest.substr(0, slash), b = rest.substr(slash + 1);
    return p + "/" + std::min(a, b) + "/" + std::max(a, b);
  }
  return "";
}

double logistic(double u) { return u >= 0 ? 1.0 / (1.0 + std::exp(-u)) : std::exp(u) / (1.0 + std::exp(u)); }

}  // namespace

std::string toString(ValueStatus s) {
  switch (s) {
    case ValueStatus::Learned: return "learned";
    case ValueStatus::Fixed: return "fixed";
    case ValueStatus::Determined: return "determined";
  }
  return "?";
}

void Parameterisation::fail(const TrainingSet& set, std::size_t path, const std::string& msg) const {
  const dsl::SourcePos& pos = set.positions()[path];
  throw LearningError(pos, msg, set.model().source(pos.file));
}

Parameterisation::Parameterisation(const TrainingSet& set, Params p) : params_(std::move(p)) {
  findValues(set);
  findGroups(set);
  makeCoordinates(set);
}

void Parameterisation::findValues(const TrainingSet& set) {
  const std::size_t n = set.paths().size();
  std::vector<std::optional<ParamRole>> role(n);
  for (const TrainingGroup& g : set.groups())
    for (const ParamUse& use : g.model.parameters.uses())
      for (std::size_t local : use.values) {
        if (local == ParamUse::kLiteral) continue;
        const std::size_t path = g.toValue[local];
        if (role[path] && *role[path] != use.role)
          fail(set, path, "parameter '" + set.paths()[path] + "' is read as a " + dsl::toString(*role[path]) +
                              " and as a " + dsl::toString(use.role) + ": it cannot be learned as one value");
        role[path] = use.role;
      }
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  std::map<std::string, std::size_t> firstOfKey;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string key = symmetricKey(set.paths()[i], params_.symmetric);
    if (key.empty()) continue;
    const auto [it, added] = firstOfKey.emplace(key, i);
    if (!added) parent[findRoot(parent, i)] = findRoot(parent, it->second);
  }
  const std::set<std::string> fixed(params_.fixed.begin(), params_.fixed.end());
  for (const auto& f : fixed)
    if (std::find(set.paths().begin(), set.paths().end(), f) == set.paths().end())
      throw InvalidArgument("fixed parameter '" + f + "': the model reads no such parameter");
  std::map<std::size_t, std::size_t> valueOfRoot;
  valueOfPath_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto [it, added] = valueOfRoot.emplace(findRoot(parent, i), values_.size());
    if (added) {
      values_.push_back(LearnedValueInfo{*role[i], {}, ValueStatus::Learned});
      given_.push_back(set.initial()[i]);
    }
    LearnedValueInfo& v = values_[it->second];
    if (v.role != *role[i])
      fail(set, i, "parameters '" + set.paths()[v.paths.front()] + "' and '" + set.paths()[i] +
                       "' are tied but read in different roles");
    v.paths.push_back(i);
    if (fixed.count(set.paths()[i])) v.status = ValueStatus::Fixed;
    valueOfPath_[i] = it->second;
  }
  for (const LearnedValueInfo& v : values_)
    if (v.role == ParamRole::CptEntry && v.paths.size() > 1)
      fail(set, v.paths[1], "cpt entry '" + set.paths()[v.paths[1]] + "' cannot be tied to another value");
}

void Parameterisation::findGroups(const TrainingSet& set) {
  groupOf_.assign(values_.size(), std::nullopt);
  std::map<std::vector<std::size_t>, std::size_t> groupOfMembers;
  std::vector<double> literalMass;
  for (const TrainingGroup& g : set.groups())
    for (const ParamUse& use : g.model.parameters.uses()) {
      if (use.role != ParamRole::CptEntry) continue;
      std::vector<std::size_t> members;
      double literal = 0.0;
      const Factor& table = g.model.graph.factor(use.factor);
      for (std::size_t i = 0; i < use.entries.size(); ++i) {
        if (use.values[i] == ParamUse::kLiteral) literal += table[use.entries[i]];
        else members.push_back(valueOfPath_[g.toValue[use.values[i]]]);
      }
      std::vector<std::size_t> sorted = members;
      std::sort(sorted.begin(), sorted.end());
      const std::size_t firstPath = values_[members.front()].paths.front();
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        fail(set, firstPath, "a cpt row reads parameter '" + set.paths()[firstPath] + "' twice");
      const auto [it, added] = groupOfMembers.emplace(sorted, groups_.size());
      if (added) {
        groups_.push_back(Group{members, {}, 1.0});
        literalMass.push_back(literal);
        for (std::size_t v : members) {
          if (groupOf_[v])
            fail(set, values_[v].paths.front(), "cpt parameter '" + set.paths()[values_[v].paths.front()] +
                                                    "' is read in rows with different sets of parameters");
          groupOf_[v] = it->second;
        }
      } else if (std::abs(literalMass[it->second] - literal) > 1e-9) {
        fail(set, firstPath, "cpt rows reading '" + set.paths()[firstPath] + "' have different literal entries");
      }
    }
  for (std::size_t k = 0; k < groups_.size(); ++k) {
    groups_[k].mass = 1.0 - literalMass[k];
    for (std::size_t v : groups_[k].members)
      if (values_[v].status == ValueStatus::Fixed) groups_[k].mass -= given_[v];
  }
}

void Parameterisation::makeCoordinates(const TrainingSet& set) {
  coordsOf_.assign(values_.size(), {});
  const double tiny = std::exp(-params_.logBound);
  const auto add = [&](std::size_t v, std::optional<std::size_t> group, double u0, double bound, double top) {
    coordsOf_[v].push_back(coords_.size());
    coords_.push_back(Coordinate{v, group});
    u0_.push_back(std::clamp(u0, -bound, top));
    lower_.push_back(-bound);
    upper_.push_back(top);
  };
  std::vector<bool> grouped(groups_.size(), false);
  for (std::size_t v = 0; v < values_.size(); ++v) {
    if (values_[v].status == ValueStatus::Fixed) continue;
    const double x = given_[v];
    if (groupOf_[v]) {
      Group& g = groups_[*groupOf_[v]];
      if (grouped[*groupOf_[v]]) continue;
      grouped[*groupOf_[v]] = true;
      std::vector<std::size_t> learned;
      for (std::size_t m : g.members)
        if (values_[m].status != ValueStatus::Fixed) learned.push_back(m);
      if (!(g.mass > 1e-12)) fail(set, values_[v].paths.front(), "the cpt row of '" + set.paths()[values_[v].paths.front()] +
                                                                     "' leaves no probability for its learned entries");
      if (learned.size() == 1) {
        values_[learned[0]].status = ValueStatus::Determined;
        continue;
      }
      for (std::size_t m : learned) {
        g.free.push_back(coords_.size());
        add(m, *groupOf_[v], std::log(std::max(given_[m], tiny * g.mass) / g.mass), params_.logBound, params_.logBound);
      }
      continue;
    }
    switch (values_[v].role) {
      case ParamRole::Potential:
      case ParamRole::PoissonRate:  // e^-lambda stays a normal double in the linear tables inference reads
        add(v, std::nullopt, std::log(std::max(x, tiny)), params_.logBound, std::min(params_.logBound, params_.logRateTop));
        break;
      case ParamRole::LogWeight: add(v, std::nullopt, x, params_.weightBound, params_.weightBound); break;
      case ParamRole::Probability: {
        const double p = std::clamp(x, logistic(-params_.logBound), logistic(params_.logBound));
        add(v, std::nullopt, std::log(p / (1.0 - p)), params_.logBound, params_.logBound);
        break;
      }
      case ParamRole::CptEntry: break;  // always in a group
    }
  }
}

std::vector<double> Parameterisation::values(const std::vector<double>& u) const {
  LOCI_REQUIRE(u.size() == coords_.size(), "parameterisation: wrong number of coordinates");
  std::vector<double> out = given_;
  for (std::size_t k = 0; k < coords_.size(); ++k) {
    if (coords_[k].group) continue;
    const std::size_t v = coords_[k].value;
    switch (values_[v].role) {
      case ParamRole::Potential:
      case ParamRole::PoissonRate: out[v] = std::exp(u[k]); break;
      case ParamRole::LogWeight: out[v] = u[k]; break;
      case ParamRole::Probability: out[v] = logistic(u[k]); break;
      case ParamRole::CptEntry: break;
    }
  }
  for (const Group& g : groups_) {
    if (g.free.empty()) {
      for (std::size_t m : g.members)
        if (values_[m].status == ValueStatus::Determined) out[m] = g.mass;
      continue;
    }
    double mx = -std::numeric_limits<double>::infinity(), total = 0.0;
    for (std::size_t k : g.free) mx = std::max(mx, u[k]);
    for (std::size_t k : g.free) total += std::exp(u[k] - mx);
    for (std::size_t k : g.free) out[coords_[k].value] = g.mass * std::exp(u[k] - mx) / total;
  }
  return out;
}

std::vector<double> Parameterisation::pathValues(const std::vector<double>& u) const {
  const std::vector<double> v = values(u);
  std::vector<double> out(valueOfPath_.size());
  for (std::size_t p = 0; p < out.size(); ++p) out[p] = v[valueOfPath_[p]];
  return out;
}

Eigen::MatrixXd Parameterisation::jacobian(const std::vector<double>& u) const {
  const std::vector<double> v = values(u);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(values_.size()), static_cast<Eigen::Index>(coords_.size()));
  for (std::size_t k = 0; k < coords_.size(); ++k) {
    const std::size_t x = coords_[k].value;
    const auto row = static_cast<Eigen::Index>(x), col = static_cast<Eigen::Index>(k);
    if (coords_[k].group) {
      const Group& g = groups_[*coords_[k].group];
      for (std::size_t kk : g.free) {
        const std::size_t y = coords_[kk].value;
        j(static_cast<Eigen::Index>(y), col) = v[y] * ((y == x ? 1.0 : 0.0) - v[x] / g.mass);
      }
      continue;
    }
    switch (values_[x].role) {
      case ParamRole::Potential:
      case ParamRole::PoissonRate: j(row, col) = v[x]; break;
      case ParamRole::LogWeight: j(row, col) = 1.0; break;
      case ParamRole::Probability: j(row, col) = v[x] * (1.0 - v[x]); break;
      case ParamRole::CptEntry: break;
    }
  }
  return j;
}

std::vector<double> Parameterisation::chain(const std::vector<double>& u, const std::vector<double>& pathGradient) const {
  const std::vector<double> v = values(u);
  std::vector<double> gv(values_.size(), 0.0);
  for (std::size_t p = 0; p < pathGradient.size(); ++p) gv[valueOfPath_[p]] += pathGradient[p];
  std::vector<double> out(coords_.size(), 0.0);
  for (std::size_t k = 0; k < coords_.size(); ++k) {
    if (coords_[k].group) continue;
    const std::size_t x = coords_[k].value;
    switch (values_[x].role) {
      case ParamRole::Potential:
      case ParamRole::PoissonRate: out[k] = gv[x] * v[x]; break;
      case ParamRole::LogWeight: out[k] = gv[x]; break;
      case ParamRole::Probability: out[k] = gv[x] * v[x] * (1.0 - v[x]); break;
      case ParamRole::CptEntry: break;
    }
  }
  for (const Group& g : groups_) {
    double s = 0.0;
    for (std::size_t k : g.free) s += gv[coords_[k].value] * v[coords_[k].value];
    for (std::size_t k : g.free) {
      const std::size_t x = coords_[k].value;
      out[k] = v[x] * (gv[x] - s / g.mass);
    }
  }
  return out;
}

bool Parameterisation::atBound(const std::vector<double>& u, std::size_t k) const {
  const double slack = 1e-6 * (upper_[k] - lower_[k]);
  return u[k] <= lower_[k] + slack || u[k] >= upper_[k] - slack;
}

}  // namespace loci::learn
