// Parameters of the geometric evaluation of a scene: the ON and IN models.
#pragma once

#include "perception/in_model.h"
#include "perception/on_model.h"

namespace loci {

struct PerceptionParams {
  OnParams on;
  InParams in;
};

}  // namespace loci
