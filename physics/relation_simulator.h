// The data generation of the reference (Sec. IV): random table scenes, settled, the
// micro-experiments for the chosen ground truths, and the 93 features of every ordered
// pair (o, o') -- o an object, o' another object or the table -- computed from the
// static scene after Gaussian pose noise (sensor error).
//
// Reproducible and parallel: scene i depends only on (seed, i). Its bodies come from
// the stream of its body set (scenesPerBodySet consecutive scenes share one, as in the
// reference), its drops, each experiment and the noise from streams of their own, so a
// scene's values do not depend on the thread that ran it, on the thread count, or on
// which other relations were measured. run() works on `threads` threads and hands the
// scenes to the sink in index order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "perception/relation_features.h"
#include "physics/causal_support.h"
#include "physics/constraint.h"
#include "physics/location_control.h"
#include "physics/protection.h"
#include "physics/relation_dataset.h"
#include "physics/support_force.h"
#include "physics/table_scene.h"

namespace loci {

struct RelationSimulatorParams {
  std::uint64_t seed = 1;
  std::size_t scenes = 100;
  std::size_t threads = 1;
  std::size_t scenesPerBodySet = 5;
  std::size_t settleAttempts = 5;  // drops of one body set before a scene is given up (unsettled)
  std::vector<FunctionalRelation> relations{kFunctionalRelations.begin(), kFunctionalRelations.end()};
  double positionNoise = 0.002;  // metres, per axis
  double rotationNoise = 0.01;   // radians, per axis of a small rotation
  TableSceneParams scene;
  SupportForceParams force;
  CausalSupportParams support;
  LocationControlParams location;
  ProtectionParams protection;
  ConstraintParams constraint;
  RelationFeatureParams features;
  // Called on the calling thread once before the first scene, with done = the first
  // scene run (0, or where a resumed run starts), then after each scene is handed over:
  // (done, total).
  std::function<void(std::size_t, std::size_t)> progress;
};

struct SimulatedScene {
  std::size_t index = 0;
  TableScene scene;            // settled, true poses
  std::vector<Pose> perceived; // noisy poses the features were computed from
  std::vector<RelationPair> pairs;
  Eigen::MatrixXd features;    // pairs x 93
  Eigen::MatrixXd truths;      // pairs x 5 (NaN: not measured)
  std::size_t steps = 0;       // physics steps it took
  double seconds = 0.0;        // wall-clock time on its thread

  // The bodies for the data file: type, friction, mass, true pose.
  nlohmann::json objectsJson() const;
};

struct SimulationSummary {
  std::size_t first = 0;  // the first scene simulated (> 0 when resuming)
  std::size_t scenes = 0, unsettled = 0, pairs = 0, steps = 0;  // of the scenes simulated
  double seconds = 0.0;  // wall clock of run()
};

class RelationSimulator {
 public:
  using Params = RelationSimulatorParams;

  explicit RelationSimulator(Params p);

  SimulatedScene simulate(std::size_t index) const;
  // Simulates scenes first .. scenes - 1, handing them to the sink in order.
  SimulationSummary run(const std::function<void(const SimulatedScene&)>& sink, std::size_t first = 0) const;
  // run() into a data file.
  SimulationSummary write(const std::string& path) const;
  // write() continuing what an interrupted write() of the same parameters left at path:
  // keeps its complete scenes, drops a cut last line and appends the rest, so the file
  // ends byte-identical to one write() (its header rewritten when the scene count
  // changed). A missing or empty file is written from the start. Throws DataError when
  // the file's header differs (naming what) or it holds more scenes than asked for,
  // FormatError for a bad line other than a cut last one.
  SimulationSummary resume(const std::string& path) const;

  // The data set header of these parameters (settings for the record).
  RelationDatasetHeader header() const;
  const Params& params() const { return params_; }

  // The seed of stream `stream` of item `item` (SplitMix64 of the three).
  static std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t item, std::uint64_t stream);
  // Pose with Gaussian noise: position per axis, rotation by exp of a Gaussian vector.
  static Pose perturb(const Pose& p, double positionNoise, double rotationNoise, SeededRandom& rng);

 private:
  Params params_;
};

}  // namespace loci
