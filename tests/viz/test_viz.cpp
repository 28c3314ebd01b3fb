#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "engine/base/error.h"
#include "viz/area_graph_dot.h"
#include "viz/belief_plot.h"
#include "viz/graphviz_renderer.h"
#include "viz/heatmap_plot.h"
#include "viz/line_plot.h"
#include "tests/support/png_inspect.h"

namespace loci::viz {
namespace {

using loci::testing::inspectPng;
using loci::testing::PngInfo;

std::vector<BeliefSeries> syntheticSeries(std::size_t rooms, std::size_t cats) {
  std::vector<BeliefSeries> out;
  for (std::size_t r = 0; r < rooms; ++r) {
    BeliefSeries s;
    s.title = "room " + std::to_string(r);
    s.truth = r % cats;
    for (std::size_t t = 0; t < 20; ++t) {
      s.steps.push_back(double(10 * r + t));
      std::vector<double> b(cats);
      double z = 0;
      for (std::size_t c = 0; c < cats; ++c) z += b[c] = std::exp((c == *s.truth ? 0.3 : 0.0) * double(t) + 0.1 * double(c));
      for (double& x : b) x /= z;
      s.beliefs.push_back(b);
    }
    out.push_back(s);
  }
  return out;
}

TEST(BeliefPlot, WritesAValidPngOfTheLayoutSize) {
  const std::vector<std::string> cats = {"hallway", "office", "kitchen", "lab", "bathroom"};
  const std::string path = (std::filesystem::temp_directory_path() / "loci_test_beliefs.png").string();
  for (std::size_t rooms : {1u, 5u, 9u}) {
    BeliefPlotParams p;
    p.columns = 3;
    BeliefPlot::writePng(path, cats, syntheticSeries(rooms, cats.size()), p);
    const PngInfo info = inspectPng(path);
    ASSERT_TRUE(info.valid) << rooms;
    const std::size_t rows = (rooms + 2) / 3;
    EXPECT_EQ(info.width, std::uint32_t(2 * p.margin + 3 * p.panelWidth));
    EXPECT_EQ(info.height, std::uint32_t(p.headerHeight + rows * p.panelHeight + p.legendHeight + p.margin));
  }
  std::filesystem::remove(path);
}

TEST(BeliefPlot, RefusesBadData) {
  const std::vector<std::string> cats = {"a", "b"};
  auto s = syntheticSeries(1, 2);
  s[0].beliefs[3][1] = std::nan("");
  EXPECT_THROW(BeliefPlot::writePng("/tmp/never.png", cats, s), InvalidArgument);
  s = syntheticSeries(1, 2);
  s[0].steps.pop_back();
  EXPECT_THROW(BeliefPlot::writePng("/tmp/never.png", cats, s), InvalidArgument);
  s = syntheticSeries(1, 3);
  EXPECT_THROW(BeliefPlot::writePng("/tmp/never.png", cats, s), InvalidArgument);
  EXPECT_THROW(BeliefPlot::writePng("/nonexistent-dir/x.png", cats, syntheticSeries(1, 2)), Error);
}

Heatmap gaussianMap(std::size_t nx, std::size_t ny, double w, double h) {
  Heatmap m;
  m.title = "test";
  m.nx = nx;
  m.ny = ny;
  m.xMax = w;
  m.yMax = h;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) m.values.push_back(std::exp(-0.1 * double((i - nx / 2) * (i - nx / 2) + j)));
  m.outlines.push_back({0.1 * w, 0.1 * h, 0.5 * w, 0.5 * h, "box"});
  m.marker = std::make_pair(0.5 * w, 0.2 * h);
  return m;
}

TEST(HeatmapPlot, WritesAValidPngOfTheLayoutSize) {
  const std::string path = (std::filesystem::temp_directory_path() / "loci_test_heatmap.png").string();
  HeatmapPlotParams p;
  p.title = "two panels";
  const std::vector<Heatmap> panels = {gaussianMap(20, 10, 2.0, 1.0), gaussianMap(7, 7, 0.5, 0.5)};
  HeatmapPlot::writePng(path, panels, p);
  const PngInfo info = inspectPng(path);
  ASSERT_TRUE(info.valid);
  const auto [w, h] = HeatmapPlot::imageSize(panels, p);
  EXPECT_EQ(info.width, std::uint32_t(w));
  EXPECT_EQ(info.height, std::uint32_t(h));
  // Metres stay square: the 2 m x 1 m panel is panelSize wide, half as high; the square
  // one panelSize on each side; each with its margins.
  EXPECT_EQ(w, 2 * (p.panelSize + 2 * p.margin));
  EXPECT_EQ(h, p.panelSize + 2 * p.margin + p.headerHeight);
  std::filesystem::remove(path);
}

TEST(HeatmapPlot, RefusesBadData) {
  EXPECT_THROW(HeatmapPlot::writePng("/tmp/never.png", {}), InvalidArgument);
  Heatmap m = gaussianMap(4, 4, 1, 1);
  m.values.pop_back();
  EXPECT_THROW(HeatmapPlot::writePng("/tmp/never.png", {m}), InvalidArgument);
  m = gaussianMap(4, 4, 1, 1);
  m.values[3] = std::nan("");
  EXPECT_THROW(HeatmapPlot::writePng("/tmp/never.png", {m}), InvalidArgument);
  m.values[3] = -1;
  EXPECT_THROW(HeatmapPlot::writePng("/tmp/never.png", {m}), InvalidArgument);
  m = gaussianMap(4, 4, 1, 1);
  m.xMax = m.xMin;
  EXPECT_THROW(HeatmapPlot::writePng("/tmp/never.png", {m}), InvalidArgument);
  EXPECT_THROW(HeatmapPlot::writePng("/nonexistent-dir/x.png", {gaussianMap(4, 4, 1, 1)}), Error);
}

TEST(LinePlot, WritesAValidPngOfTheGivenSize) {
  const std::string path = (std::filesystem::temp_directory_path() / "loci_test_lines.png").string();
  LinePlotParams p;
  p.title = "cost against depth";
  p.width = 640;
  p.height = 420;
  p.integerX = true;
  const std::vector<LineSeries> series = {{"a", {1, 2, 3}, {10, 8, 7.5}, {0.5, 0.4, 0.3}},
                                          {"b", {1, 2, 3}, {11, 9, 9}, {}},
                                          {"flat", {1, 3}, {5, 5}, {}}};
  LinePlot::writePng(path, series, p);
  const PngInfo info = inspectPng(path);
  ASSERT_TRUE(info.valid);
  EXPECT_EQ(info.width, 640u);
  EXPECT_EQ(info.height, 420u);
  // One point, or all points equal, still gives a picture.
  LinePlot::writePng(path, {{"one", {2}, {3}, {}}});
  EXPECT_TRUE(inspectPng(path).valid);
  std::filesystem::remove(path);
}

TEST(LinePlot, RefusesBadData) {
  EXPECT_THROW(LinePlot::writePng("/tmp/never.png", {}), InvalidArgument);
  EXPECT_THROW(LinePlot::writePng("/tmp/never.png", {{"a", {1, 2}, {1}, {}}}), InvalidArgument);
  EXPECT_THROW(LinePlot::writePng("/tmp/never.png", {{"a", {1}, {std::nan("")}, {}}}), InvalidArgument);
  EXPECT_THROW(LinePlot::writePng("/tmp/never.png", {{"a", {1}, {1}, {-1}}}), InvalidArgument);
  EXPECT_THROW(LinePlot::writePng("/tmp/never.png", {{"a", {1}, {1}, {1, 2}}}), InvalidArgument);
  LinePlotParams tiny;
  tiny.width = 100;
  EXPECT_THROW(LinePlot::writePng("/tmp/never.png", {{"a", {1}, {1}, {}}}, tiny), InvalidArgument);
  EXPECT_THROW(LinePlot::writePng("/nonexistent-dir/x.png", {{"a", {1}, {1}, {}}}), Error);
}

TEST(AreaGraphDot, HoldsTheNodesAndEdges) {
  std::vector<AreaGraphNode> nodes(4);
  const std::vector<std::string> cats = {"hallway", "office", "kitchen", "lab"};
  for (unsigned i = 0; i < 4; ++i) {
    nodes[i].id = i * 10 + 1;
    nodes[i].category = cats[i];
    nodes[i].categoryIndex = i;
    nodes[i].probability = 0.5 + 0.1 * i;
    nodes[i].truth = i == 3 ? "kitchen" : cats[i];
  }
  nodes[1].name = "R\"1";  // quotes are escaped
  const std::vector<AreaGraphEdge> edges = {{1, 11, "door 5"}, {1, 21, ""}, {1, 31, ""}};
  const std::string dot = areaGraphDot(nodes, edges);
  std::set<std::string> nodeIds, edgePairs;
  const std::regex nodeRe(R"(^\s*a(\d+) \[label="area (\d+)[^\n]*$)"), edgeRe(R"(^\s*a(\d+) -- a(\d+)\b)");
  std::istringstream in(dot);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, nodeRe)) {
      EXPECT_EQ(m[1], m[2]);
      nodeIds.insert(m[1]);
    }
    if (std::regex_search(line, m, edgeRe)) edgePairs.insert(std::string(m[1]) + "-" + std::string(m[2]));
  }
  EXPECT_EQ(nodeIds, (std::set<std::string>{"1", "11", "21", "31"}));
  EXPECT_EQ(edgePairs, (std::set<std::string>{"1-11", "1-21", "1-31"}));
  EXPECT_NE(dot.find("office 0.60"), std::string::npos);
  EXPECT_NE(dot.find("R\\\"1"), std::string::npos);
  EXPECT_NE(dot.find("label=\"door 5\""), std::string::npos);
  EXPECT_NE(dot.find("color=\"#d00000\""), std::string::npos);  // a wrong label is flagged
  EXPECT_THROW(areaGraphDot(nodes, {{1, 99, ""}}), InvalidArgument);

  if (GraphvizRenderer::find("dot").empty()) GTEST_SKIP() << "graphviz not installed";
  const auto dir = std::filesystem::temp_directory_path();
  const std::string dotPath = (dir / "loci_test_areas.dot").string(), pngPath = (dir / "loci_test_areas.png").string();
  writeTextFile(dotPath, dot);
  ASSERT_EQ(GraphvizRenderer::renderPng(dotPath, pngPath), RenderStatus::Rendered);
  EXPECT_TRUE(inspectPng(pngPath).valid);
  std::filesystem::remove(dotPath);
  std::filesystem::remove(pngPath);
}

TEST(GraphvizRenderer, MissingProgramIsNotAnError) {
  EXPECT_EQ(GraphvizRenderer::find("no-such-graphviz-program"), "");
  GraphvizParams p;
  p.program = "no-such-graphviz-program";
  EXPECT_EQ(GraphvizRenderer::renderPng("/tmp/x.dot", "/tmp/x.png", p), RenderStatus::NotInstalled);
}

}  // namespace
}  // namespace loci::viz
