// Perceptual model of ON (support), after Sjöö et al. (reference report, Sec. II-A):
// three criteria, each in [0, 1], multiplied:
//
//   ON = D * S * V
//   D (distance)    = exp(-d / separationFalloff)   for d >= 0  (apparent separation)
//                     exp( d / penetrationFalloff)  for d <  0  (apparent interpenetration)
//       d = signed distance of trajector to landmark (geometry/signed_distance.h)
//   S (stability)   = 1                             if s <= 0
//                     exp(-s / stabilityFalloff)    otherwise
//       s = horizontal distance of the trajector's centre of mass outside the support
//           polygon (geometry/contact_region.h); S = 0 when no contact zone exists
//   V (verticality) = exp(-(1 - n . up) / verticalityFalloff)
//       n = contact normal, the unit direction from landmark to trajector of the
//           minimum-distance (or minimum-translation) vector; 1 for a horizontal
//           contact surface with the trajector on top, falling as it turns vertical.
//           With compound shapes several part pairs may be (nearly) equally close, as
//           a book on a box floor that also touches a wall: of the pairs within the
//           contact tolerance of the smallest distance, the most upward normal is the
//           supporting one (contactOf).
//
// A product rather than a weighted sum because each criterion is necessary: a floating
// or toppling object is not supported however well the others score. Falloffs are in
// metres except verticalityFalloff (dimensionless, 1 - cos of the tilt).
#pragma once

#include <ostream>
#include <vector>

#include <Eigen/Core>

#include "geometry/contact_region.h"
#include "geometry/signed_distance.h"
#include "geometry/world_shape.h"

namespace loci {

struct OnParams {
  double separationFalloff = 0.005;
  double penetrationFalloff = 0.005;
  double stabilityFalloff = 0.02;
  double verticalityFalloff = 0.2;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // against gravity
  // When D * V is below this, S (the costly part) is not computed and ON is reported 0.
  double negligible = 1e-12;
  ContactParams contact;
};

struct OnTerms {
  double distance = 0.0;     // D
  double stability = 0.0;    // S
  double verticality = 0.0;  // V
  double value = 0.0;        // D * S * V
  double signedDistance = 0.0;
  double comOffset = 0.0;  // s: > 0 outside the support polygon
  Eigen::Vector3d contactNormal = Eigen::Vector3d::UnitZ();

  void print(std::ostream& os) const;
};

class OnModel {
 public:
  // Throws InvalidArgument unless every falloff is positive and up is non-zero.
  explicit OnModel(OnParams params = {});

  OnTerms evaluate(const WorldShape& trajector, const WorldShape& landmark) const;
  // With the signed distance already known (e.g. from a cached Minkowski difference).
  OnTerms evaluate(const WorldShape& trajector, const WorldShape& landmark, const SignedDistance& sd) const;
  double value(const WorldShape& trajector, const WorldShape& landmark) const { return evaluate(trajector, landmark).value; }

  // From the signed distances of all part pairs: the smallest distance, with the most
  // upward normal among the pairs within contact.tolerance of it.
  SignedDistance contactOf(const std::vector<SignedDistance>& partDistances) const;

  // D and V alone (cheap: no contact computation).
  double distanceTerm(double signedDistance) const;
  // The gap beyond which D < negligible, so that ON is exactly 0 for any two shapes
  // whose bounding boxes are further apart: separationFalloff * ln(1 / negligible), at
  // least 0; infinity when negligible <= 0 (nothing is skipped).
  double zeroBeyondGap() const;
  // The mean of D over signed distances uniform in [lo, hi] (closed form; D(lo) when
  // lo == hi): D integrated over a cell across which the distance varies.
  double averagedDistanceTerm(double lo, double hi) const;
  double verticalityTerm(const Eigen::Vector3d& contactNormal) const;

  const OnParams& params() const { return params_; }

 private:
  OnParams params_;
};

}  // namespace loci
