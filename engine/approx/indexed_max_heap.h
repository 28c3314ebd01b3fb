// A max-heap over the items 0..n-1 with a key each, whose keys can be changed in
// O(log n): the priority queue of residual belief propagation.
//
// 4-ary, with each key stored next to its item in the heap array: a node's children
// share one cache line and comparisons need no indirection, which matters because
// residual BP touches the heap at random places millions of times.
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
  explicit IndexedMaxHeap(const std::vector<double>& keys);

  std::size_t size() const { return heap_.size(); }
  bool empty() const { return heap_.empty(); }
  // The item with the largest key (ties: any), and that key.
  std::uint32_t top() const { return heap_[0].item; }
  double topKey() const { return heap_[0].key; }
  double key(std::uint32_t item) const { return heap_[pos_[item]].key; }
  void update(std::uint32_t item, double key);
  // Adds the item size() with the given key (O(log n)).
  void push(double key);

  void print(std::ostream& os) const;
  // The heap property holds and the position index is consistent.
  bool valid() const;

 private:
  static constexpr std::size_t kArity = 4;
  struct Node {
    double key;
    std::uint32_t item;
  };
  void siftUp(std::size_t pos, Node n);
  void siftDown(std::size_t pos, Node n);
  void place(std::size_t pos, Node n) {
    heap_[pos] = n;
    pos_[n.item] = static_cast<std::uint32_t>(pos);
  }

  std::vector<Node> heap_;          // heap order
  std::vector<std::uint32_t> pos_;  // item -> heap position
};

}  // namespace loci
