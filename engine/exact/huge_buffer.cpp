#include "engine/exact/huge_buffer.h"

#include <new>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace loci {

namespace {
constexpr std::size_t kMapAbove = std::size_t{1} << 20;  // bytes; smaller arrays use new[]
constexpr std::size_t kHugePage = std::size_t{1} << 21;
}  // namespace

HugeBuffer::HugeBuffer(std::size_t n) : size_(n) {
  const std::size_t bytes = n * sizeof(double);
#if defined(__linux__)
  if (bytes >= kMapAbove) {
    const std::size_t len = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = mmap(nullptr, len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    madvise(p, len, MADV_HUGEPAGE);  // a hint: failure only costs speed
    data_ = static_cast<double*>(p);
    bytes_ = len;
    return;
  }
#endif
  data_ = new double[n > 0 ? n : 1];
}

HugeBuffer::~HugeBuffer() { release(); }

HugeBuffer::HugeBuffer(HugeBuffer&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      bytes_(std::exchange(other.bytes_, 0)) {}

HugeBuffer& HugeBuffer::operator=(HugeBuffer&& other) noexcept {
  if (this != &other) {
    release();
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    bytes_ = std::exchange(other.bytes_, 0);
  }
  return *this;
}

void HugeBuffer::release() {
  if (!data_) return;
#if defined(__linux__)
  if (bytes_ > 0) {
    munmap(data_, bytes_);
    data_ = nullptr;
    return;
  }
#endif
  delete[] data_;
  data_ = nullptr;
}

}  // namespace loci
