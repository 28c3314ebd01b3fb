// A large, uninitialised array of doubles for the junction tree's tables. On Linux one of
// 1 MiB or more is mapped directly and marked for transparent huge pages: first touching
// hundreds of MB in 4 KiB pages costs more than the inference itself on a virtual machine.
#pragma once

#include <cstddef>

namespace loci {

class HugeBuffer {
 public:
  HugeBuffer() = default;
  explicit HugeBuffer(std::size_t n);
  ~HugeBuffer();
  HugeBuffer(const HugeBuffer&) = delete;
  HugeBuffer& operator=(const HugeBuffer&) = delete;
  HugeBuffer(HugeBuffer&& other) noexcept;
  HugeBuffer& operator=(HugeBuffer&& other) noexcept;

  double* data() { return data_; }
  const double* data() const { return data_; }
  std::size_t size() const { return size_; }
  double& operator[](std::size_t i) { return data_[i]; }
  double operator[](std::size_t i) const { return data_[i]; }

 private:
  void release();

  double* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t bytes_ = 0;  // mapped length (0: allocated with new[])
};

}  // namespace loci
