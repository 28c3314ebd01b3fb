#include "engine/approx/indexed_max_heap.h"

#include <algorithm>
#include <limits>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

IndexedMaxHeap::IndexedMaxHeap(const std::vector<double>& keys) {
  LOCI_REQUIRE(keys.size() < std::numeric_limits<std::uint32_t>::max(), "heap: too many items");
  heap_.resize(keys.size());
  pos_.resize(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) place(i, {keys[i], static_cast<std::uint32_t>(i)});
  if (heap_.size() > 1)
    for (std::size_t i = (heap_.size() - 2) / kArity + 1; i-- > 0;) siftDown(i, heap_[i]);
}

void IndexedMaxHeap::update(std::uint32_t item, double key) {
  LOCI_REQUIRE(item < pos_.size(), "heap: no item " + std::to_string(item));
  const std::size_t p = pos_[item];
  const double old = heap_[p].key;
  if (key > old)
    siftUp(p, {key, item});
  else if (key < old)
    siftDown(p, {key, item});
}

void IndexedMaxHeap::push(double key) {
  LOCI_REQUIRE(heap_.size() + 1 < std::numeric_limits<std::uint32_t>::max(), "heap: too many items");
  const auto item = static_cast<std::uint32_t>(heap_.size());
  heap_.push_back({key, item});
  pos_.push_back(item);
  siftUp(item, {key, item});
}

void IndexedMaxHeap::siftUp(std::size_t pos, Node n) {
  while (pos > 0) {
    const std::size_t parent = (pos - 1) / kArity;
    if (!(heap_[parent].key < n.key)) break;
    place(pos, heap_[parent]);
    pos = parent;
  }
  place(pos, n);
}

void IndexedMaxHeap::siftDown(std::size_t pos, Node n) {
  const std::size_t size = heap_.size();
  for (;;) {
    const std::size_t first = kArity * pos + 1;
    if (first >= size) break;
    const std::size_t last = std::min(first + kArity, size);
    std::size_t best = first;
    for (std::size_t c = first + 1; c < last; ++c)
      if (heap_[c].key > heap_[best].key) best = c;
    if (!(heap_[best].key > n.key)) break;
    place(pos, heap_[best]);
    pos = best;
  }
  place(pos, n);
}

void IndexedMaxHeap::print(std::ostream& os) const {
  os << "IndexedMaxHeap: " << heap_.size() << " items";
  if (!heap_.empty()) os << ", top " << top() << " (key " << topKey() << ")";
  os << "\n";
}

bool IndexedMaxHeap::valid() const {
  for (std::size_t p = 0; p < heap_.size(); ++p) {
    if (pos_[heap_[p].item] != p) return false;
    if (p > 0 && heap_[(p - 1) / kArity].key < heap_[p].key) return false;
  }
  return true;
}

}  // namespace loci
