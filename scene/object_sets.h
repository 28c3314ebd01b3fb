// ObjectSets: sets of a forest's objects as rows of 64-bit words (as many words as the
// objects need), with the few set operations the forest solvers use on one row.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace loci {

class ObjectSets {
 public:
  using Word = std::uint64_t;

  // Words per set for n objects (at least 1).
  static std::size_t wordsFor(std::size_t n) { return n == 0 ? 1 : (n + 63) / 64; }

  ObjectSets() = default;
  ObjectSets(std::size_t sets, std::size_t words) : words_(words), bits_(sets * words, 0) {}

  std::size_t words() const { return words_; }
  std::size_t size() const { return bits_.size() / words_; }
  // Keeps the first sets; new ones are empty.
  void resize(std::size_t sets) { bits_.resize(sets * words_, 0); }
  Word* operator[](std::size_t i) { return bits_.data() + i * words_; }
  const Word* operator[](std::size_t i) const { return bits_.data() + i * words_; }

  // Operations on one row of w words.
  static bool has(const Word* s, int i) { return (s[i >> 6] >> (i & 63)) & 1; }
  static void add(Word* s, int i) { s[i >> 6] |= Word{1} << (i & 63); }
  static void remove(Word* s, int i) { s[i >> 6] &= ~(Word{1} << (i & 63)); }
  static void clear(Word* s, std::size_t w) {
    for (std::size_t k = 0; k < w; ++k) s[k] = 0;
  }
  static void copy(Word* d, const Word* s, std::size_t w) {
    for (std::size_t k = 0; k < w; ++k) d[k] = s[k];
  }
  static void unite(Word* d, const Word* s, std::size_t w) {
    for (std::size_t k = 0; k < w; ++k) d[k] |= s[k];
  }
  // a is a subset of b.
  static bool subset(const Word* a, const Word* b, std::size_t w) {
    for (std::size_t k = 0; k < w; ++k)
      if (a[k] & ~b[k]) return false;
    return true;
  }
  // f(i) for every i in s, lowest first.
  template <class F>
  static void forEach(const Word* s, std::size_t w, F&& f) {
    for (std::size_t k = 0; k < w; ++k)
      for (Word m = s[k]; m; m &= m - 1) f(static_cast<int>(64 * k) + std::countr_zero(m));
  }

 private:
  std::size_t words_ = 1;
  std::vector<Word> bits_;
};

}  // namespace loci
