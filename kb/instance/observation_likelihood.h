// The factor a place's property observation puts on its area's property variable.
//  - A classifier distribution q (by value name) is used as the likelihood itself,
//    f(v) = q(v), as the reference attaches the classifier's output to the property.
//    Every value must be listed; the entries must sum to 1 within 1e-3.
//  - A label l with confidence c becomes f(l) = c and f(v) = (1 - c) / (K - 1) for the
//    other K - 1 values.
// Throws InvalidArgument (unknown property value, bad numbers).
#pragma once

#include <vector>

#include "kb/instance/map_types.h"
#include "kb/default/property_model.h"

namespace loci {

std::vector<double> observationLikelihood(const PropertyObservation& o, const PropertyModel& property);

}  // namespace loci
