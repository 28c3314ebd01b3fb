// Evidence gathered over the places of an area: every property observation is one
// factor, listed with its place (the conceptual map puts it on that place's property
// variable; logLikelihood sums the logs of the factors it holds), and the object
// detections of the area's places add up.
//
// Object counts: count reports at different places are taken to be of different objects
// (the robot reports an object where it finds it), so the area's reported count is their
// sum k, with likelihood P(k | n) under the detector model (kb/default/detector_model.h). Each
// yes/no report is its own factor P(report | n). Door places belong to no area; their
// observations count once the place stops being a door.
#pragma once

#include <cstddef>
#include <vector>

#include "kb/default/detector_model.h"
#include "kb/instance/map_types.h"

namespace loci {

struct PlaceFactor {
  PlaceId place = 0;
  std::vector<double> likelihood;  // over the property's values
};

struct AreaPropertyEvidence {
  std::vector<PlaceFactor> factors;
  // sum_i log f_i(v); all zeros when there is no evidence. -inf where a factor is 0.
  std::vector<double> logLikelihood(std::size_t numValues) const;
};

struct AreaObjectEvidence {
  std::size_t countReports = 0;  // number of count reports (0: the class was not counted)
  std::size_t totalCount = 0;    // sum of the reported counts
  std::vector<bool> presenceReports;

  bool empty() const { return countReports == 0 && presenceReports.empty(); }
  // log P(reports | n) over count states n = 0..maxCount (the last meaning "or more").
  std::vector<double> logLikelihood(const DetectorModel& d, std::size_t maxCount) const;
};

}  // namespace loci
