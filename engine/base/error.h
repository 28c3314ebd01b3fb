// Typed errors of loci. Everything the library throws derives from loci::Error, so a
// caller can catch one type; the subclasses say what went wrong.
#pragma once

#include <stdexcept>
#include <string>

namespace loci {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A caller passed a value the API does not accept (bad id, wrong size, ...).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

// The evidence has probability zero under the model (Z = 0).
class InconsistentEvidence : public Error {
 public:
  using Error::Error;
};

// A normalisation met a table whose total mass is zero.
class ZeroMass : public Error {
 public:
  using Error::Error;
};

// Exact inference refused because a table would exceed the configured limit.
class ModelTooLarge : public Error {
 public:
  using Error::Error;
};

// A file could not be read: names the file and line.
class FormatError : public Error {
 public:
  FormatError(std::string file, std::size_t line, const std::string& what)
      : Error(file + ":" + std::to_string(line) + ": " + what), file_(std::move(file)), line_(line) {}
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }

 private:
  std::string file_;
  std::size_t line_;
};

// Input data (JSON) was invalid: names the JSON path, e.g. /objects/2/pose, and, once
// known, the file: "FILE: /objects/2/pose: what".
class DataError : public Error {
 public:
  DataError(std::string path, std::string what)
      : Error(path + ": " + what), path_(std::move(path)), detail_(std::move(what)) {}
  // The same error naming the file the document came from.
  DataError inFile(const std::string& file) const {
    DataError e(file + ": " + path_, detail_);
    e.path_ = path_;
    e.file_ = file;
    return e;
  }
  const std::string& path() const { return path_; }
  const std::string& detail() const { return detail_; }  // the message without path and file
  const std::string& file() const { return file_; }      // "" until inFile names it

 private:
  std::string path_;
  std::string detail_;
  std::string file_;
};

}  // namespace loci

// A check that stays in release builds (unlike assert): throws loci::InvalidArgument.
#define LOCI_REQUIRE(cond, msg)                                        \
  do {                                                                 \
    if (!(cond)) throw ::loci::InvalidArgument(std::string(msg));      \
  } while (false)
