#include "kb/instance/instance_update.h"

#include <ostream>
#include <string>

#include "engine/base/error.h"

namespace loci {

namespace {
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

bool InstanceUpdate::isTopological() const {
  return !std::holds_alternative<ObserveProperty>(v_) && !std::holds_alternative<DetectObject>(v_);
}

void InstanceUpdate::applyTo(InstanceKnowledge& k) const {
  std::visit(Overloaded{[&](const AddPlace& u) {
                          if (u.from) LOCI_REQUIRE(k.hasPlace(*u.from) && *u.from != u.place.id,
                                                   "place " + std::to_string(u.place.id) + " reached from unknown place " +
                                                       std::to_string(*u.from));
                          k.addPlace(u.place);
                          if (u.from) k.addEdge(*u.from, u.place.id);
                        },
                        [&](const RemovePlace& u) { k.removePlace(u.place); },
                        [&](const AddEdge& u) { k.addEdge(u.a, u.b); },
                        [&](const RemoveEdge& u) { k.removeEdge(u.a, u.b); },
                        [&](const MarkDoor& u) { k.setDoor(u.place, u.door); },
                        [&](const ObserveProperty& u) { k.observe(u.observation); },
                        [&](const DetectObject& u) { k.detect(u.detection); }},
             v_);
}

void InstanceUpdate::print(std::ostream& os) const {
  std::visit(Overloaded{[&](const AddPlace& u) {
                          os << "add ";
                          u.place.print(os);
                          if (u.from) os << " from " << *u.from;
                        },
                        [&](const RemovePlace& u) { os << "remove place " << u.place; },
                        [&](const AddEdge& u) { os << "add edge " << u.a << " - " << u.b; },
                        [&](const RemoveEdge& u) { os << "remove edge " << u.a << " - " << u.b; },
                        [&](const MarkDoor& u) { os << (u.door ? "mark door " : "unmark door ") << u.place; },
                        [&](const ObserveProperty& u) { u.observation.print(os); },
                        [&](const DetectObject& u) { u.detection.print(os); }},
             v_);
}

bool InstanceUpdate::equals(const InstanceUpdate& other, double tol) const {
  if (v_.index() != other.v_.index()) return false;
  return std::visit(
      Overloaded{[&](const AddPlace& u) { return u.place.equals(std::get<AddPlace>(other.v_).place, tol); },
                 [&](const RemovePlace& u) { return u.place == std::get<RemovePlace>(other.v_).place; },
                 [&](const AddEdge& u) {
                   const auto& o = std::get<AddEdge>(other.v_);
                   return u.a == o.a && u.b == o.b;
                 },
                 [&](const RemoveEdge& u) {
                   const auto& o = std::get<RemoveEdge>(other.v_);
                   return u.a == o.a && u.b == o.b;
                 },
                 [&](const MarkDoor& u) {
                   const auto& o = std::get<MarkDoor>(other.v_);
                   return u.place == o.place && u.door == o.door;
                 },
                 [&](const ObserveProperty& u) {
                   return u.observation.equals(std::get<ObserveProperty>(other.v_).observation, tol);
                 },
                 [&](const DetectObject& u) {
                   return u.detection.equals(std::get<DetectObject>(other.v_).detection);
                 }},
      v_);
}

std::ostream& operator<<(std::ostream& os, const InstanceUpdate& u) {
  u.print(os);
  return os;
}

}  // namespace loci
