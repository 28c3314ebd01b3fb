// Parameters of the geometric evaluation of a scene: the ON and IN models.
#pragma once

#include "kb/scene/in_model.h"
#include "kb/scene/on_model.h"

namespace loci {

struct PerceptionParams {
  OnParams on;
  InParams in;
};

}  // namespace loci
