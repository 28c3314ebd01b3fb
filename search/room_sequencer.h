// The first half of the decomposition of sec. V: one room searched on its own, as one
// ordered list of its available actions; the decomposed planner then chooses rooms only.
//
// Greedy list: repeatedly the available action with the largest success mass per
// failure cost, pi_a / c_f(a) (the room's own costs, no travel; ties: the lower index),
// recomputed after each projected failure. For independent configurations (each
// configuration detected by one action of the room, no after_failed) this index order is
// the optimal order of the room: by eq. (6) the expected cost of running all of them is
//   sum_k Q_{k-1} c_f(k) + sum_k pi_k (c_s(k) - c_f(k)),
// the second sum does not depend on the order, and swapping neighbours i, j changes
// the first by pi_i c_f(j) - pi_j c_f(i).
//
// Special configurations: an action that an after_failed entry makes cheaper once
// another action of the room (its enabler) has failed, e.g. the book on the table once
// the table was found. With any in the room the list comes from the restricted forward
// projection: a candidate policy is a prefix completed greedily, valued by its expected
// cost by eq. (6) with E = 0 after the room's last action (the mass elsewhere counts as
// failure). Step k extends every kept prefix by each available action and keeps the
// cheapest candidate and, for each special pair, the cheapest candidate whose prefix
// holds the enabler, so an enabler that pays off only later is not pruned; it ends when
// the one prefix kept holds every enabler. The list is the cheapest candidate met.
#pragma once

#include <cstddef>
#include <vector>

#include "search/projection.h"

namespace loci::search {

class RoomSequencer {
 public:
  // `pr` is used as scratch and restored on return.
  static std::vector<std::size_t> order(Projection& pr, std::size_t room);
};

}  // namespace loci::search
