#include "engine/indexed_max_heap.h"

#include <limits>
#include <ostream>

#include "engine/error.h"

namespace loci {

IndexedMaxHeap::IndexedMaxHeap(std::vector<double> keys) : key_(std::move(keys)) {
  LOCI_REQUIRE(key_.size() < std::numeric_limits<std::uint32_t>::max(), "heap: too many items");
  heap_.resize(key_.size());
  pos_.resize(key_.size());
  for (std::size_t i = 0; i < key_.size(); ++i) place(i, static_cast<std::uint32_t>(i));
  for (std::size_t i = heap_.size() / 2; i-- > 0;) siftDown(i);
}

void IndexedMaxHeap::update(std::uint32_t item, double key) {
  LOCI_REQUIRE(item < key_.size(), "heap: no item " + std::to_string(item));
  const double old = key_[item];
  key_[item] = key;
  if (key > old)
    siftUp(pos_[item]);
  else if (key < old)
    siftDown(pos_[item]);
}

void IndexedMaxHeap::siftUp(std::size_t pos) {
  const std::uint32_t item = heap_[pos];
  const double k = key_[item];
  while (pos > 0) {
    const std::size_t parent = (pos - 1) / 2;
    if (!(key_[heap_[parent]] < k)) break;
    place(pos, heap_[parent]);
    pos = parent;
  }
  place(pos, item);
}

void IndexedMaxHeap::siftDown(std::size_t pos) {
  const std::size_t n = heap_.size();
  const std::uint32_t item = heap_[pos];
  const double k = key_[item];
  for (;;) {
    std::size_t child = 2 * pos + 1;
    if (child >= n) break;
    if (child + 1 < n && key_[heap_[child + 1]] > key_[heap_[child]]) ++child;
    if (!(key_[heap_[child]] > k)) break;
    place(pos, heap_[child]);
    pos = child;
  }
  place(pos, item);
}

void IndexedMaxHeap::print(std::ostream& os) const {
  os << "IndexedMaxHeap: " << heap_.size() << " items";
  if (!heap_.empty()) os << ", top " << top() << " (key " << topKey() << ")";
  os << "\n";
}

bool IndexedMaxHeap::valid() const {
  for (std::size_t p = 0; p < heap_.size(); ++p) {
    if (pos_[heap_[p]] != p) return false;
    if (p > 0 && key_[heap_[(p - 1) / 2]] < key_[heap_[p]]) return false;
  }
  return true;
}

}  // namespace loci
