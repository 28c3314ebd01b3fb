#include "sim/labelled_scenes.h"

#include <cmath>

#include "engine/base/seeded_random.h"
#include "geometry/world_shape.h"
#include "perception/perception_json.h"
#include "sim/synthetic_scenes.h"

namespace loci {

namespace {

const Eigen::Vector3d kBook(0.2, 0.15, 0.03);
const Eigen::Vector3d kTable(1.0, 0.8, 0.05);

double between(SeededRandom& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }

// The open box of the synthetic scenes, through the perception reader.
GeometrySpec openBox() {
  const nlohmann::json doc{{"objects", {{{"id", "box"}, {"geometry", testing::openBoxGeometry()}, {"pose", {{"position", {0, 0, 0}}}}}}}};
  return *parsePerception(doc).objects.front().geometry;
}

}  // namespace

std::vector<learn::OnLabel> labelledOnPairs(const LabelledScenesParams& p) {
  SeededRandom rng(p.seed);
  OnParams evaluation = p.truth.on;
  evaluation.negligible = 0.0;
  const OnModel model(evaluation);
  std::vector<learn::OnLabel> out;
  for (std::size_t i = 0; i < p.pairs; ++i) {
    Pose table;
    table.position = Eigen::Vector3d(0, 0, 0.7);
    table.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(between(rng, 0.0, p.tiltMax), Eigen::Vector3d::UnitY()));
    Pose book;
    book.orientation = table.orientation;
    const double rest = 0.5 * (kTable.z() + kBook.z());
    book.position = table.apply(Eigen::Vector3d(between(rng, p.shiftMin, p.shiftMax), 0, rest + between(rng, p.gapMin, p.gapMax)));
    learn::OnLabel l;
    l.terms = model.evaluate(WorldShape::place(GeometrySpec::box(kBook), book), WorldShape::place(GeometrySpec::box(kTable), table));
    l.on = rng.bernoulli(l.terms.value);
    out.push_back(l);
  }
  return out;
}

std::vector<learn::InLabel> labelledInPairs(const LabelledScenesParams& p) {
  SeededRandom rng(p.seed ^ 0x1A5E11EDull);
  const InModel model(p.truth.in);
  const WorldShape box = WorldShape::place(openBox(), Pose{});
  std::vector<learn::InLabel> out;
  for (std::size_t i = 0; i < p.pairs; ++i) {
    Pose book;
    const double floorTop = 0.01;  // the box's bottom plate is 1 cm thick
    book.position = Eigen::Vector3d(0, 0, floorTop + 0.5 * kBook.z() + between(rng, p.raiseMin, p.raiseMax));
    learn::InLabel l;
    l.terms = model.evaluate(WorldShape::place(GeometrySpec::box(kBook), book), box);
    l.in = rng.bernoulli(l.terms.value);
    out.push_back(l);
  }
  return out;
}

}  // namespace loci
