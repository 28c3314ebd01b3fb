// One change of the instance knowledge, as produced by the robot (or the exploration
// simulator) and consumed by MapState: the stream the incremental inference follows.
#pragma once

#include <iosfwd>
#include <optional>
#include <type_traits>
#include <variant>

#include "kb/instance/instance_knowledge.h"

namespace loci {

// A new place; with `from`, the robot reached it from that (existing) place, and the
// edge is added in the same update, so the place joins the area at once instead of
// appearing as an area of its own first.
struct AddPlace {
  Place place;
  std::optional<PlaceId> from;
};
struct RemovePlace { PlaceId place = 0; };
struct AddEdge { PlaceId a = 0, b = 0; };
struct RemoveEdge { PlaceId a = 0, b = 0; };
struct MarkDoor { PlaceId place = 0; bool door = true; };
struct ObserveProperty { PropertyObservation observation; };
struct DetectObject { ObjectDetection detection; };

class InstanceUpdate {
 public:
  using Variant = std::variant<AddPlace, RemovePlace, AddEdge, RemoveEdge, MarkDoor, ObserveProperty, DetectObject>;

  // Implicit from any of the update records, so that m.apply(MarkDoor{3}) reads well.
  template <class T>
    requires std::is_constructible_v<Variant, T&&> && (!std::is_same_v<std::decay_t<T>, InstanceUpdate>)
  InstanceUpdate(T&& u) : v_(std::forward<T>(u)) {}  // NOLINT(google-explicit-constructor)
  const Variant& get() const { return v_; }
  // True for updates that can change the segmentation (places, edges, doors).
  bool isTopological() const;
  // Applies to the store (throws InvalidArgument as its methods do).
  void applyTo(InstanceKnowledge& k) const;

  void print(std::ostream& os) const;
  bool equals(const InstanceUpdate& other, double tol = 1e-9) const;

 private:
  Variant v_;
};

std::ostream& operator<<(std::ostream& os, const InstanceUpdate& u);

}  // namespace loci
