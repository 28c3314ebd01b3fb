// Reading a JSON document from a file, the one way every loci input does it: a file
// that cannot be opened or is not JSON is a FormatError naming the file (and the line
// of a syntax error); a file past the byte limit, or not a regular file, is a FileError
// before it is read; a key given twice in one object is a DataError naming its path
// ("FILE: /objects/0/position: key 'position' is given twice"). What the document means
// is checked by its reader, which names JSON paths (DataError).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace loci {

// What a JSON reader accepts (docs/limits.md). The parsed document takes several times
// the bytes of its text, so the limit bounds memory too.
struct JsonLimits {
  std::size_t maxFileBytes = std::size_t{64} << 20;  // the CLI's --max-json-bytes
};

// The limits readJsonFile(path, what) applies: JsonLimits{} unless a program set others
// (the CLI does, from --max-json-bytes, before any command reads a file).
const JsonLimits& defaultJsonLimits();
void setDefaultJsonLimits(const JsonLimits& limits);

// `what` names the document in the message ("instance file", "floor plan", ...).
nlohmann::json readJsonFile(const std::string& path, const std::string& what);
nlohmann::json readJsonFile(const std::string& path, const std::string& what, const JsonLimits& limits);
// The same for a document held in memory; `name` stands for its file in the message.
nlohmann::json parseJsonText(const std::string& text, const std::string& name, const std::string& what);

}  // namespace loci
