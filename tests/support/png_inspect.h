// Checks a PNG file the way a decoder would start to: the signature, IHDR first (its
// width and height), every chunk's CRC, IEND last. For the tests of the PNG writers.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace loci::testing {

inline std::vector<unsigned char> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::uint32_t be32(const std::vector<unsigned char>& b, std::size_t at) {
  return (std::uint32_t(b[at]) << 24) | (std::uint32_t(b[at + 1]) << 16) | (std::uint32_t(b[at + 2]) << 8) | b[at + 3];
}

// CRC-32 of PNG chunks (ISO 3309), written out for the check.
inline std::uint32_t crc32(const unsigned char* p, std::size_t n) {
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

struct PngInfo {
  bool valid = false;
  std::uint32_t width = 0, height = 0;
};

// Walks the chunks: signature, IHDR first, every CRC right, IEND last.
inline PngInfo inspectPng(const std::string& path) {
  const auto b = readBytes(path);
  PngInfo info;
  const std::array<unsigned char, 8> sig = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 8 || !std::equal(sig.begin(), sig.end(), b.begin())) return info;
  std::size_t at = 8;
  bool first = true, sawEnd = false;
  while (at + 12 <= b.size()) {
    const std::uint32_t len = be32(b, at);
    if (at + 12 + len > b.size()) return info;
    const std::string type(b.begin() + at + 4, b.begin() + at + 8);
    if (crc32(&b[at + 4], 4 + len) != be32(b, at + 8 + len)) return info;
    if (first) {
      if (type != "IHDR") return info;
      info.width = be32(b, at + 8);
      info.height = be32(b, at + 12);
      first = false;
    }
    at += 12 + len;
    if (type == "IEND") {
      sawEnd = at == b.size();
      break;
    }
  }
  info.valid = sawEnd;
  return info;
}

}  // namespace loci::testing
