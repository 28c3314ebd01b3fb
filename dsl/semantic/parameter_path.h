// How a param("...") path names a place in a parameter YAML: its keys, split at '/' or
// '.' (empty parts dropped). Shared by the parameter reader and the learned-parameter writer.
#pragma once

#include <string>
#include <vector>

namespace loci::dsl {

std::vector<std::string> splitParameterPath(const std::string& path);

}  // namespace loci::dsl
