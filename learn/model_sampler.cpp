#include "learn/model_sampler.h"

#include <algorithm>
#include <limits>

#include "engine/base/error.h"

namespace loci::learn {

struct ModelSampler::Component {
  enum class Kind { Uniform, Forward, Exact, Gibbs } kind = Kind::Uniform;
  const dsl::ChainComponent* source = nullptr;
  // Gibbs: the component's own graph over its variables and parents (ids renumbered
  // in order), and the chain.
  std::vector<VarId> members;  // old ids of the local graph's variables
  std::unique_ptr<GibbsSampler> chain;
};

ModelSampler::ModelSampler(const dsl::GroundModel& model, Params p) : model_(model), params_(p), rng_(p.seed) {
  const FactorGraph& g = model_.graph;
  for (std::size_t ci = 0; ci < model_.components.size(); ++ci) {
    const dsl::ChainComponent& c = model_.components[ci];
    Component out;
    out.source = &c;
    double states = 1.0;
    for (VarId v : c.variables) states *= static_cast<double>(g.variable(v).card());
    if (c.factors.empty()) out.kind = Component::Kind::Uniform;
    else if (c.selfNormalised && c.variables.size() == 1) out.kind = Component::Kind::Forward;
    else if (states <= static_cast<double>(params_.exactStates)) out.kind = Component::Kind::Exact;
    else out.kind = Component::Kind::Gibbs;
    if (out.kind == Component::Kind::Gibbs) {
      for (VarId v : c.variables)
        if (model_.auxiliary[v])
          throw InvalidArgument("sampling: the chain component holding '" + g.variable(v).name() + "' has " +
                                std::to_string(static_cast<long double>(states)) +
                                " joint states, too many to draw exactly (limit " + std::to_string(params_.exactStates) +
                                "), and auxiliary variables, which Gibbs sampling cannot move");
      out.members = c.variables;
      out.members.insert(out.members.end(), c.parents.begin(), c.parents.end());
      std::sort(out.members.begin(), out.members.end());
      FactorGraph local;
      for (VarId v : out.members) local.addVariable(g.variable(v));
      const auto localId = [&](VarId v) {
        return static_cast<VarId>(std::lower_bound(out.members.begin(), out.members.end(), v) - out.members.begin());
      };
      for (std::size_t a : c.factors) {
        const Factor& f = g.factor(a);
        std::vector<VarId> vars;
        for (VarId v : f.vars()) vars.push_back(localId(v));
        local.addFactor(Factor(vars, f.cards(), f.values(), f.space()));
      }
      GibbsSamplerParams gp = params_.gibbs;
      gp.seed = params_.seed * 0x9E3779B97F4A7C15ull + ci + 1;
      out.chain = std::make_unique<GibbsSampler>(local, gp);
    }
    components_.push_back(std::move(out));
  }
}

ModelSampler::~ModelSampler() = default;

std::vector<std::size_t> ModelSampler::draw() {
  const FactorGraph& g = model_.graph;
  std::vector<std::size_t> x(g.numVariables(), 0);
  for (Component& c : components_) {
    switch (c.kind) {
      case Component::Kind::Uniform:
        for (VarId v : c.source->variables) x[v] = rng_.index(g.variable(v).card());
        break;
      case Component::Kind::Forward:
      case Component::Kind::Exact: drawExact(c, x); break;
      case Component::Kind::Gibbs: drawGibbs(c, x); break;
    }
  }
  return x;
}

void ModelSampler::drawExact(const Component& c, std::vector<std::size_t>& x) {
  const FactorGraph& g = model_.graph;
  Factor joint;
  for (std::size_t a : c.source->factors) {
    Factor f = g.factor(a);
    for (VarId p : c.source->parents)
      if (f.contains(p)) f = f.reduce(p, x[p]);
    joint *= f;
  }
  const Factor lin = joint.toLinear();
  if (!(lin.total() > 0.0))
    throw InconsistentEvidence("sampling: the chain component of '" + g.variable(c.source->variables.front()).name() +
                               "' has probability zero given its parents' states");
  std::size_t idx = rng_.categorical(lin.values());
  for (std::size_t k = 0; k < lin.vars().size(); ++k) {
    x[lin.vars()[k]] = idx % lin.cards()[k];
    idx /= lin.cards()[k];
  }
}

void ModelSampler::drawGibbs(Component& c, std::vector<std::size_t>& x) {
  GibbsSampler& chain = *c.chain;
  for (VarId p : c.source->parents) {
    const auto local = static_cast<VarId>(std::lower_bound(c.members.begin(), c.members.end(), p) - c.members.begin());
    chain.clamp(local, x[p]);
  }
  // New parents can make the chain's state impossible: start it again then.
  if (chain.logScore() == -std::numeric_limits<double>::infinity()) chain.start();
  const std::vector<std::size_t>& s = chain.sample();
  for (std::size_t i = 0; i < c.members.size(); ++i) x[c.members[i]] = s[i];
}

std::size_t ModelSampler::forwardComponents() const {
  return static_cast<std::size_t>(std::count_if(components_.begin(), components_.end(),
                                                [](const Component& c) { return c.kind == Component::Kind::Forward; }));
}

std::size_t ModelSampler::exactComponents() const {
  return static_cast<std::size_t>(std::count_if(components_.begin(), components_.end(),
                                                [](const Component& c) { return c.kind == Component::Kind::Exact; }));
}

std::size_t ModelSampler::gibbsComponents() const {
  return static_cast<std::size_t>(std::count_if(components_.begin(), components_.end(),
                                                [](const Component& c) { return c.kind == Component::Kind::Gibbs; }));
}

}  // namespace loci::learn
