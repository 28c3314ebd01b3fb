#include "kb/default/default_knowledge.h"

#include <cmath>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

DefaultKnowledge::DefaultKnowledge(std::vector<std::string> categories, std::vector<double> connectivity,
                                   double connectivityDefault, std::vector<PropertyModel> properties,
                                   std::vector<ObjectClassModel> objectClasses, DetectorModel defaultDetector,
                                   std::map<std::string, std::map<std::string, DetectorModel>> detectorsByContext,
                                   RelationPriors relations)
    : categories_(std::move(categories)),
      connectivity_(std::move(connectivity)),
      connectivityDefault_(connectivityDefault),
      properties_(std::move(properties)),
      objectClasses_(std::move(objectClasses)),
      defaultDetector_(defaultDetector),
      detectors_(std::move(detectorsByContext)),
      relations_(std::move(relations)) {
  const std::size_t n = categories_.size();
  LOCI_REQUIRE(n > 0, "knowledge has no room categories");
  LOCI_REQUIRE(connectivity_.size() == n * n, "connectivity table has the wrong size");
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const double v = connectivity_[a * n + b];
      LOCI_REQUIRE(std::isfinite(v) && v >= 0, "connectivity potentials must be finite and >= 0");
      LOCI_REQUIRE(v == connectivity_[b * n + a], "connectivity table is not symmetric");
    }
  for (const auto& p : properties_)
    LOCI_REQUIRE(p.rows().size() == n, "property '" + p.name() + "' lacks rows");
  for (const auto& o : objectClasses_)
    LOCI_REQUIRE(o.numCategories() == n, "object class '" + o.name() + "' lacks categories");
  defaultDetector_.check();
  for (const auto& [ctx, m] : detectors_)
    for (const auto& [cls, d] : m) d.check();
}

std::optional<std::size_t> DefaultKnowledge::categoryIndex(const std::string& name) const {
  for (std::size_t i = 0; i < categories_.size(); ++i)
    if (categories_[i] == name) return i;
  return std::nullopt;
}

std::size_t DefaultKnowledge::categoryIndexOrThrow(const std::string& name) const {
  const auto i = categoryIndex(name);
  if (!i) throw InvalidArgument("unknown room category '" + name + "'");
  return *i;
}

double DefaultKnowledge::connectivity(std::size_t a, std::size_t b) const {
  const std::size_t n = categories_.size();
  LOCI_REQUIRE(a < n && b < n, "category index out of range");
  return connectivity_[a * n + b];
}

const PropertyModel* DefaultKnowledge::findProperty(const std::string& name) const {
  for (const auto& p : properties_)
    if (p.name() == name) return &p;
  return nullptr;
}

const PropertyModel& DefaultKnowledge::property(const std::string& name) const {
  const PropertyModel* p = findProperty(name);
  if (!p) throw InvalidArgument("unknown room property '" + name + "'");
  return *p;
}

const ObjectClassModel* DefaultKnowledge::findObjectClass(const std::string& name) const {
  for (const auto& o : objectClasses_)
    if (o.name() == name) return &o;
  return nullptr;
}

const ObjectClassModel& DefaultKnowledge::objectClass(const std::string& name) const {
  const ObjectClassModel* o = findObjectClass(name);
  if (!o) throw InvalidArgument("unknown object class '" + name + "'");
  return *o;
}

const DetectorModel& DefaultKnowledge::detector(const std::string& objectClass, const std::string& context) const {
  const auto c = detectors_.find(context);
  if (c != detectors_.end()) {
    const auto d = c->second.find(objectClass);
    if (d != c->second.end()) return d->second;
  }
  return defaultDetector_;
}

void DefaultKnowledge::print(std::ostream& os) const {
  os << "categories:";
  for (const auto& c : categories_) os << " " << c;
  os << "\nconnectivity (default " << connectivityDefault_ << "):\n";
  const std::size_t n = categories_.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a; b < n; ++b)
      if (connectivity_[a * n + b] != connectivityDefault_)
        os << "  " << categories_[a] << " - " << categories_[b] << ": " << connectivity_[a * n + b] << "\n";
  for (const auto& p : properties_) p.print(os, categories_);
  for (const auto& o : objectClasses_) o.print(os, categories_);
  os << "default ";
  defaultDetector_.print(os);
  os << "\n";
  for (const auto& [ctx, m] : detectors_)
    for (const auto& [cls, d] : m) {
      os << ctx << " " << cls << " ";
      d.print(os);
      os << "\n";
    }
  if (!relations_.empty()) relations_.print(os);
}

bool DefaultKnowledge::equals(const DefaultKnowledge& other, double tol) const {
  if (categories_ != other.categories_ || properties_.size() != other.properties_.size() ||
      objectClasses_.size() != other.objectClasses_.size() || detectors_.size() != other.detectors_.size())
    return false;
  if (std::abs(connectivityDefault_ - other.connectivityDefault_) > tol) return false;
  for (std::size_t i = 0; i < connectivity_.size(); ++i)
    if (std::abs(connectivity_[i] - other.connectivity_[i]) > tol) return false;
  for (std::size_t i = 0; i < properties_.size(); ++i)
    if (!properties_[i].equals(other.properties_[i], tol)) return false;
  for (std::size_t i = 0; i < objectClasses_.size(); ++i)
    if (!objectClasses_[i].equals(other.objectClasses_[i], tol)) return false;
  if (!defaultDetector_.equals(other.defaultDetector_, tol) || !relations_.equals(other.relations_, tol)) return false;
  for (const auto& [ctx, m] : detectors_) {
    const auto o = other.detectors_.find(ctx);
    if (o == other.detectors_.end() || o->second.size() != m.size()) return false;
    for (const auto& [cls, d] : m) {
      const auto od = o->second.find(cls);
      if (od == o->second.end() || !d.equals(od->second, tol)) return false;
    }
  }
  return true;
}

std::ostream& operator<<(std::ostream& os, const DefaultKnowledge& k) {
  k.print(os);
  return os;
}

}  // namespace loci
