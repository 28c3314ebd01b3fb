// Reader of the perception JSON (schema: docs/perception-json.md) into a Scene.
//
// Validation is complete before anything is returned: every error throws
// loci::DataError naming the JSON path of the offending value (for example
// /objects/2/geometry/size/1), and file syntax errors throw FormatError(file:line).
// Unknown members are rejected so that a misspelt key cannot silently drop data.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "perception/scene.h"

namespace loci {

struct PerceptionJsonParams {
  double quaternionNormTolerance = 0.01;  // |q| must lie in [1 - tol, 1 + tol]; q is then normalised
  double coplanarTolerance = 1e-6;        // relative smallest singular value of a vertex set
};

Scene parsePerception(const nlohmann::json& doc, const PerceptionJsonParams& params = {});
Scene parsePerceptionText(const std::string& text, const PerceptionJsonParams& params = {});
Scene loadPerceptionFile(const std::string& path, const PerceptionJsonParams& params = {});

}  // namespace loci
