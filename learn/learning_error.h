// The error of a model that cannot be learned as asked: a value read in two roles, a
// cpt row sharing only part of its values with another, a tie or a fixed value that
// does not fit. It names the model line that reads the value.
#pragma once

#include "dsl/parser/diagnostic.h"

namespace loci::learn {

class LearningError : public dsl::ModelError {
 public:
  using ModelError::ModelError;
};

}  // namespace loci::learn
