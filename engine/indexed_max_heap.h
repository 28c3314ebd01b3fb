// A binary max-heap over the items 0..n-1 with a key each, whose keys can be changed in
// O(log n): the priority queue of residual belief propagation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <vector>

namespace loci {

class IndexedMaxHeap {
 public:
  IndexedMaxHeap() = default;
  // Every item 0..keys.size()-1 is in the heap with its key (O(n) heapify).
  explicit IndexedMaxHeap(std::vector<double> keys);

  std::size_t size() const { return heap_.size(); }
  bool empty() const { return heap_.empty(); }
  // The item with the largest key (ties: any), and that key.
  std::uint32_t top() const { return heap_[0]; }
  double topKey() const { return key_[heap_[0]]; }
  double key(std::uint32_t item) const { return key_[item]; }
  void update(std::uint32_t item, double key);

  void print(std::ostream& os) const;
  // The heap property holds and the position index is consistent.
  bool valid() const;

 private:
  void siftUp(std::size_t pos);
  void siftDown(std::size_t pos);
  void place(std::size_t pos, std::uint32_t item) {
    heap_[pos] = item;
    pos_[item] = static_cast<std::uint32_t>(pos);
  }

  std::vector<std::uint32_t> heap_;  // heap order -> item
  std::vector<std::uint32_t> pos_;   // item -> heap position
  std::vector<double> key_;          // item -> key
};

}  // namespace loci
