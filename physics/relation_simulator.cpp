#include "physics/relation_simulator.h"

#include <atomic>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include <Eigen/Geometry>

#include "engine/base/error.h"
#include "engine/base/stopwatch.h"

namespace loci {
namespace {

// Stream numbers of a scene's random sources.
enum Stream : std::uint64_t { kBodies = 1, kDrops = 2, kNoise = 3, kExperiments = 10 };

Eigen::MatrixXd nanMatrix(std::size_t n) {
  return Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n),
                                   std::numeric_limits<double>::quiet_NaN());
}

}  // namespace

RelationSimulator::RelationSimulator(Params p) : params_(std::move(p)) {
  LOCI_REQUIRE(params_.threads >= 1, "RelationSimulatorParams: threads must be at least 1");
  LOCI_REQUIRE(params_.scenesPerBodySet >= 1 && params_.settleAttempts >= 1,
               "RelationSimulatorParams: scenesPerBodySet and settleAttempts must be at least 1");
  LOCI_REQUIRE(params_.positionNoise >= 0 && params_.rotationNoise >= 0, "RelationSimulatorParams: noise must be >= 0");
}

std::uint64_t RelationSimulator::streamSeed(std::uint64_t seed, std::uint64_t item, std::uint64_t stream) {
  SeededRandom r(seed);
  std::uint64_t s = r.next() ^ (item * 0x9E3779B97F4A7C15ull);
  SeededRandom r2(s);
  return SeededRandom(r2.next() ^ (stream * 0xC2B2AE3D27D4EB4Full)).next();
}

Pose RelationSimulator::perturb(const Pose& p, double positionNoise, double rotationNoise, SeededRandom& rng) {
  Pose out = p;
  for (int k = 0; k < 3; ++k) out.position(k) += positionNoise * rng.normal();
  const Eigen::Vector3d w(rotationNoise * rng.normal(), rotationNoise * rng.normal(), rotationNoise * rng.normal());
  if (w.norm() > 0) out.orientation = (Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized())) * p.orientation).normalized();
  return out;
}

SimulatedScene RelationSimulator::simulate(std::size_t index) const {
  const Stopwatch clock;
  const std::size_t steps0 = PhysicsWorld::threadSteps();
  const auto& p = params_;
  SimulatedScene out;
  out.index = index;
  SeededRandom bodies(streamSeed(p.seed, index / p.scenesPerBodySet, kBodies));
  out.scene = TableScene::randomBodies(bodies, p.scene);
  SeededRandom drops(streamSeed(p.seed, index, kDrops));
  for (std::size_t attempt = 0; attempt < p.settleAttempts && !out.scene.settled; ++attempt) {
    out.scene.redraw(drops, p.scene);
    out.scene.settle(drops, p.scene);
  }
  const TableScene& scene = out.scene;
  const std::size_t n = scene.size();
  out.features.resize(0, static_cast<Eigen::Index>(RelationFeatures::kCount));
  out.truths.resize(0, static_cast<Eigen::Index>(kFunctionalRelations.size()));
  if (!scene.settled) {
    out.steps = PhysicsWorld::threadSteps() - steps0;
    out.seconds = clock.seconds();
    return out;
  }

  std::array<TruthMatrix, 5> truth;
  for (auto& t : truth) t = nanMatrix(n);
  const PhysicsWorldParams& world = p.scene.world;
  for (FunctionalRelation r : p.relations) {
    SeededRandom rng(streamSeed(p.seed, index, kExperiments + relationIndex(r)));
    TruthMatrix& t = truth[relationIndex(r)];
    switch (r) {
      case FunctionalRelation::FOR: t = SupportForce(p.force).run(scene, world); break;
      case FunctionalRelation::SUP: t = CausalSupport(p.support).run(scene, world); break;
      case FunctionalRelation::LOC: t = LocationControl(p.location).run(scene, rng, world); break;
      case FunctionalRelation::PRO: t = Protection(p.protection).run(scene, rng, world); break;
      case FunctionalRelation::CON: t = Constraint(p.constraint).run(scene, rng, world); break;
    }
  }

  SeededRandom noise(streamSeed(p.seed, index, kNoise));
  const RelationFeatures features(p.features);
  std::vector<FeatureBody> perceived;
  for (const SimBody& b : scene.bodies) {
    out.perceived.push_back(perturb(b.pose, p.positionNoise, p.rotationNoise, noise));
    perceived.push_back(features.prepare(b.shape.geometry(), out.perceived.back()));
  }
  const std::size_t m = (n - 1) * (n - 1);
  out.features.resize(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(RelationFeatures::kCount));
  out.truths.resize(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(kFunctionalRelations.size()));
  for (std::size_t o = 1; o < n; ++o)
    for (std::size_t l = 0; l < n; ++l) {
      if (l == o) continue;
      const auto row = static_cast<Eigen::Index>(out.pairs.size());
      out.pairs.push_back(RelationPair{static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(o),
                                       static_cast<std::uint32_t>(l), scene.bodies[o].shape.type(),
                                       scene.bodies[l].shape.type()});
      out.features.row(row) = features.compute(perceived[o], perceived[l]).transpose();
      for (std::size_t r = 0; r < truth.size(); ++r)
        out.truths(row, static_cast<Eigen::Index>(r)) = truth[r](static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(l));
    }
  out.steps = PhysicsWorld::threadSteps() - steps0;
  out.seconds = clock.seconds();
  return out;
}

nlohmann::json SimulatedScene::objectsJson() const {
  nlohmann::json objs = nlohmann::json::array();
  for (const SimBody& b : scene.bodies) {
    const auto& q = b.pose.orientation;
    objs.push_back({{"type", bodyTypeName(b.shape.type())},
                    {"extent", {b.shape.extent().x(), b.shape.extent().y(), b.shape.extent().z()}},
                    {"friction", b.friction},
                    {"mass", b.mass},
                    {"position", {b.pose.position.x(), b.pose.position.y(), b.pose.position.z()}},
                    {"orientation", {q.w(), q.x(), q.y(), q.z()}}});
  }
  return objs;
}

SimulationSummary RelationSimulator::run(const std::function<void(const SimulatedScene&)>& sink,
                                         std::size_t first) const {
  const Stopwatch clock;
  SimulationSummary summary;
  summary.first = first;
  const std::size_t total = params_.scenes;
  const std::size_t window = 4 * params_.threads;  // scenes simulated ahead of the sink
  std::mutex m;
  std::condition_variable cv;
  std::map<std::size_t, SimulatedScene> ready;
  std::size_t handed = first;
  std::atomic<std::size_t> next{first};
  std::exception_ptr failure;

  auto worker = [&] {
    for (;;) {
      const std::size_t i = next++;
      if (i >= total) return;
      {
        std::unique_lock lock(m);
        cv.wait(lock, [&] { return i < handed + window || failure; });
        if (failure) return;
      }
      try {
        SimulatedScene s = simulate(i);
        const std::lock_guard lock(m);
        ready.emplace(i, std::move(s));
      } catch (...) {
        const std::lock_guard lock(m);
        if (!failure) failure = std::current_exception();
      }
      cv.notify_all();
    }
  };
  if (params_.progress) params_.progress(first, total);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < params_.threads; ++t) threads.emplace_back(worker);
  try {
    for (std::size_t i = first; i < total; ++i) {
      SimulatedScene s;
      {
        std::unique_lock lock(m);
        cv.wait(lock, [&] { return ready.count(i) > 0 || failure; });
        if (failure) std::rethrow_exception(failure);
        s = std::move(ready.at(i));
        ready.erase(i);
        handed = i + 1;
      }
      cv.notify_all();
      sink(s);
      summary.scenes++;
      summary.unsettled += s.scene.settled ? 0 : 1;
      summary.pairs += s.pairs.size();
      summary.steps += s.steps;
      if (params_.progress) params_.progress(i + 1, total);
    }
  } catch (...) {
    {
      const std::lock_guard lock(m);
      if (!failure) failure = std::current_exception();
    }
    cv.notify_all();
    for (auto& t : threads) t.join();
    throw;
  }
  for (auto& t : threads) t.join();
  summary.seconds = clock.seconds();
  return summary;
}

RelationDatasetHeader RelationSimulator::header() const {
  RelationDatasetHeader h;
  h.seed = params_.seed;
  h.scenes = params_.scenes;
  nlohmann::json rel = nlohmann::json::array();
  for (FunctionalRelation r : params_.relations) rel.push_back(functionalRelationName(r));
  nlohmann::json types = nlohmann::json::array();
  for (BodyType t : params_.scene.types) types.push_back(bodyTypeName(t));
  h.settings = {{"measured", rel},
                {"types", types},
                {"objects", {params_.scene.minObjects, params_.scene.maxObjects}},
                {"scenes_per_body_set", params_.scenesPerBodySet},
                {"position_noise", params_.positionNoise},
                {"rotation_noise", params_.rotationNoise},
                {"time_step", params_.scene.world.timeStep}};
  return h;
}

namespace {

SimulationSummary runInto(const RelationSimulator& sim, RelationDataWriter& writer, std::size_t first) {
  const SimulationSummary s = sim.run(
      [&](const SimulatedScene& sc) {
        writer.writeScene(sc.index, sc.scene.settled, sc.objectsJson(), sc.pairs, sc.features, sc.truths);
      },
      first);
  writer.close();
  return s;
}

}  // namespace

SimulationSummary RelationSimulator::write(const std::string& path) const {
  RelationDataWriter writer(path, header());
  return runInto(*this, writer, 0);
}

SimulationSummary RelationSimulator::resume(const std::string& path) const {
  if (!std::filesystem::exists(path)) return write(path);
  const RelationDataPrefix keep = RelationDataset::scanPrefix(path);
  const RelationDatasetHeader h = header();
  if (!keep.headerLine.empty()) {
    const std::string diff = headerMismatch(keep.header, h);
    if (!diff.empty())
      throw DataError(path, "written with other settings than this command, cannot resume (" + diff + ")");
    if (keep.scenes > params_.scenes)
      throw DataError(path, "holds " + std::to_string(keep.scenes) + " scenes, more than the " +
                                std::to_string(params_.scenes) + " asked for");
  }
  RelationDataWriter writer(path, h, keep);
  return runInto(*this, writer, keep.scenes);
}

}  // namespace loci
