// Reading an input file whole, safely: only a regular file (a directory would read as
// empty, a device such as /dev/zero never ends), and only up to a size limit, checked
// before reading and again while reading (a file may grow).
#pragma once

#include <cstddef>
#include <string>

#include "engine/base/error.h"

namespace loci {

// A file that could not be read; what() is "FILE:0: cannot read WHAT: REASON".
class FileError : public FormatError {
 public:
  FileError(std::string path, const std::string& what, std::string reason)
      : FormatError(std::move(path), 0, "cannot read " + what + ": " + reason), reason_(std::move(reason)) {}
  // Why, without the file name ("it is a directory, not a regular file", ...).
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

// The content of the regular file at `path`, of at most maxBytes bytes; `what` names
// the file's role in messages ("model file", "knowledge file"). Throws FileError.
std::string readRegularFile(const std::string& path, std::size_t maxBytes, const std::string& what);

}  // namespace loci
