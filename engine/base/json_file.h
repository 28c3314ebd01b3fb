// Reading a JSON document from a file, the one way every loci input does it: a file
// that cannot be opened or is not JSON is a FormatError naming the file (and the line
// of a syntax error); a key given twice in one object is a DataError naming its path
// ("FILE: /objects/0/position: key 'position' is given twice"). What the document means is checked by its reader, which names
// JSON paths (DataError).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace loci {

// `what` names the document in the message ("instance file", "floor plan", ...).
nlohmann::json readJsonFile(const std::string& path, const std::string& what);
// The same for a document held in memory; `name` stands for its file in the message.
nlohmann::json parseJsonText(const std::string& text, const std::string& name, const std::string& what);

}  // namespace loci
