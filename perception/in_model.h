// Perceptual model of IN (containment), the reference's eqs. (1)-(2):
//
//   IN     = IN_con * IN_pen
//   IN_con = vol(T ∩ hull(C)) / vol(T)     summed over the convex parts of T; hull(C) is
//            the convex hull of all parts of the container (its "interior")
//   IN_pen = 1 for d >= 0, exp(d / penetrationFalloff) for d < 0, with d the signed
//            distance between T and the container's actual parts (not its hull), so an
//            object resting inside a bowl is not penalised but one sunk into its wall is.
#pragma once

#include <ostream>

#include "geometry/halfspace_intersection.h"
#include "geometry/signed_distance.h"
#include "geometry/world_shape.h"

namespace loci {

struct InParams {
  double penetrationFalloff = 0.005;  // metres
  IntersectionParams intersection;
};

struct InTerms {
  double containment = 0.0;  // IN_con
  double penetration = 0.0;  // IN_pen
  double value = 0.0;
  double signedDistance = 0.0;

  void print(std::ostream& os) const;
};

class InModel {
 public:
  // Throws InvalidArgument unless the falloff is positive.
  explicit InModel(InParams params = {});

  InTerms evaluate(const WorldShape& trajector, const WorldShape& container) const;
  InTerms evaluate(const WorldShape& trajector, const WorldShape& container, const SignedDistance& sd) const;
  double value(const WorldShape& trajector, const WorldShape& container) const {
    return evaluate(trajector, container).value;
  }
  // IN_con alone.
  double containment(const WorldShape& trajector, const WorldShape& container) const;
  // IN_pen of one signed distance, and its mean over distances uniform in [lo, hi]
  // (closed form; the value at lo when lo == hi).
  double penetrationTerm(double signedDistance) const;
  double averagedPenetrationTerm(double lo, double hi) const;

  const InParams& params() const { return params_; }

 private:
  InParams params_;
};

}  // namespace loci
