#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "engine/error.h"
#include "viz/area_graph_dot.h"
#include "viz/belief_plot.h"
#include "viz/graphviz_renderer.h"

namespace loci::viz {
namespace {

std::vector<unsigned char> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t be32(const std::vector<unsigned char>& b, std::size_t at) {
  return (std::uint32_t(b[at]) << 24) | (std::uint32_t(b[at + 1]) << 16) | (std::uint32_t(b[at + 2]) << 8) | b[at + 3];
}

// CRC-32 of PNG chunks (ISO 3309), written out for the check.
std::uint32_t crc32(const unsigned char* p, std::size_t n) {
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

struct PngInfo {
  bool valid = false;
  std::uint32_t width = 0, height = 0;
};

// Walks the chunks: signature, IHDR first, every CRC right, IEND last.
PngInfo inspectPng(const std::string& path) {
  const auto b = readBytes(path);
  PngInfo info;
  const std::array<unsigned char, 8> sig = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 8 || !std::equal(sig.begin(), sig.end(), b.begin())) return info;
  std::size_t at = 8;
  bool first = true, sawEnd = false;
  while (at + 12 <= b.size()) {
    const std::uint32_t len = be32(b, at);
    if (at + 12 + len > b.size()) return info;
    const std::string type(b.begin() + at + 4, b.begin() + at + 8);
    if (crc32(&b[at + 4], 4 + len) != be32(b, at + 8 + len)) return info;
    if (first) {
      if (type != "IHDR") return info;
      info.width = be32(b, at + 8);
      info.height = be32(b, at + 12);
      first = false;
    }
    at += 12 + len;
    if (type == "IEND") {
      sawEnd = at == b.size();
      break;
    }
  }
  info.valid = sawEnd;
  return info;
}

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
