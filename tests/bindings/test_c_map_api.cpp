// The C API's conceptual map against the C++ ConceptualMap fed the same documents.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bindings/c/loci.h"
#include "engine/base/json_file.h"
#include "kb/instance/instance_json.h"
#include "kb/default/knowledge_base.h"
#include "map/conceptual_map.h"

namespace {

std::string root() { return LOCI_SOURCE_DIR; }
std::string kbDefault() { return loci::KnowledgeBase::defaultFile(); }
std::string kbSite() { return root() + "/examples/map/site-example.yaml"; }

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CMapApi, BeliefsMatchTheConceptualMap) {
  const std::string files[] = {kbDefault(), kbSite()};
  const char* names[] = {files[0].c_str(), files[1].c_str()};
  loci_map* m = nullptr;
  ASSERT_EQ(loci_map_new(names, 2, &m), LOCI_OK) << loci_last_error();
  const std::string doc = readText(root() + "/examples/map/instances-example.json");
  double ms = -1;
  ASSERT_EQ(loci_map_apply_json(m, doc.c_str(), &ms), LOCI_OK) << loci_last_error();
  EXPECT_GE(ms, 0.0);
  // A later document refers to an earlier place.
  const char* more = R"({"detections": [{"place": 6, "class": "computer", "present": true}]})";
  ASSERT_EQ(loci_map_apply_json(m, more, nullptr), LOCI_OK) << loci_last_error();

  const loci::KnowledgeBase kb = loci::KnowledgeBase::load({files[0], files[1]});
  loci::ConceptualMap ref(kb.knowledge());
  ref.applyAll(loci::readInstanceUpdates(loci::parseJsonText(doc, "doc", "doc"), &kb.knowledge()));
  ref.applyAll(loci::readInstanceUpdates(loci::parseJsonText(more, "more", "more"), &kb.knowledge(),
                                         &ref.state().instance()));

  const std::vector<loci::AreaId> areas = ref.areas();
  ASSERT_EQ(loci_map_num_areas(m), areas.size());
  std::vector<uint32_t> ids(areas.size());
  ASSERT_EQ(loci_map_area_ids(m, ids.data(), ids.size()), LOCI_OK);
  const size_t nc = loci_map_num_categories(m);
  ASSERT_EQ(nc, kb.knowledge().numCategories());
  EXPECT_EQ(std::string(loci_map_category_name(m, 0)), kb.knowledge().categories()[0]);
  EXPECT_EQ(loci_map_category_name(m, nc), nullptr);
  std::vector<size_t> labels(areas.size());
  ASSERT_EQ(loci_map_labelling(m, labels.data(), labels.size()), LOCI_OK);
  const loci::MapLabelling refLabels = ref.mapLabelling();
  for (size_t i = 0; i < areas.size(); ++i) {
    ASSERT_EQ(ids[i], areas[i]);
    std::vector<double> b(nc);
    ASSERT_EQ(loci_map_category_belief(m, ids[i], b.data(), b.size()), LOCI_OK);
    const std::vector<double> want = ref.categoryBelief(areas[i]);
    for (size_t c = 0; c < nc; ++c) EXPECT_NEAR(b[c], want[c], 1e-12);
    double p = -1;
    ASSERT_EQ(loci_map_presence(m, ids[i], "computer", &p), LOCI_OK);
    EXPECT_NEAR(p, ref.presence(areas[i], "computer"), 1e-12);
    EXPECT_EQ(labels[i], refLabels.category.at(areas[i]));
  }
  double pc = -1;
  ASSERT_EQ(loci_map_presence_given_category(m, "computer", "doubleoffice", &pc), LOCI_OK);
  EXPECT_NEAR(pc, ref.presenceGivenCategory("computer", "doubleoffice"), 1e-15);

  // Errors: status codes and messages, never a crash.
  std::vector<double> small(1);
  EXPECT_EQ(loci_map_category_belief(m, ids[0], small.data(), small.size()), LOCI_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(loci_last_error()).find("capacity"), std::string::npos);
  EXPECT_EQ(loci_map_presence(m, 9999, "computer", &pc), LOCI_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(loci_map_presence(m, ids[0], "unicorn", &pc), LOCI_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(loci_map_apply_json(m, R"({"detections": [{"place": 77, "class": "computer", "count": 1}]})", nullptr),
            LOCI_ERR_DATA);
  EXPECT_NE(std::string(loci_last_error()).find("/detections/0/place"), std::string::npos) << loci_last_error();
  EXPECT_EQ(loci_map_apply_json(m, "{ not json", nullptr), LOCI_ERR_FORMAT);
  EXPECT_EQ(loci_map_apply_json(m, nullptr, nullptr), LOCI_ERR_INVALID_ARGUMENT);
  loci_map_free(m);

  const char* missing[] = {"/nonexistent/kb.yaml"};
  loci_map* none = nullptr;
  EXPECT_EQ(loci_map_new(missing, 1, &none), LOCI_ERR_FORMAT);
  EXPECT_EQ(none, nullptr);
}

// The certificate of loci_map_labelling_certified is the C++ MapLabelling's, on the
// junction-tree path and on the TRW-S path (forced by a clique limit of 1).
TEST(CMapApi, LabellingCertificateMatchesTheConceptualMap) {
  const std::string files[] = {kbDefault(), kbSite()};
  const char* names[] = {files[0].c_str(), files[1].c_str()};
  const std::string doc = readText(root() + "/examples/map/instances-example.json");
  const loci::KnowledgeBase kb = loci::KnowledgeBase::load({files[0], files[1]});
  double jtScore = 0;
  for (const double limit : {1e6, 1.0}) {
    SCOPED_TRACE("clique limit " + std::to_string(limit));
    loci_map* m = nullptr;
    ASSERT_EQ(loci_map_new(names, 2, &m), LOCI_OK) << loci_last_error();
    ASSERT_EQ(loci_map_set_exact_map_max_clique_entries(m, limit), LOCI_OK) << loci_last_error();
    ASSERT_EQ(loci_map_apply_json(m, doc.c_str(), nullptr), LOCI_OK) << loci_last_error();
    loci::ConceptualMapParams p;
    p.exactMapMaxCliqueEntries = limit;
    loci::ConceptualMap ref(kb.knowledge(), p);
    ref.applyAll(loci::readInstanceUpdates(loci::parseJsonText(doc, "doc", "doc"), &kb.knowledge()));
    const loci::MapLabelling want = ref.mapLabelling();

    const std::vector<loci::AreaId> areas = ref.areas();
    std::vector<size_t> labels(areas.size());
    loci_map_certificate c;
    ASSERT_EQ(loci_map_labelling_certified(m, labels.data(), labels.size(), &c), LOCI_OK) << loci_last_error();
    const bool trws = limit == 1.0;
    EXPECT_EQ(want.method, trws ? "trws" : "jt");
    EXPECT_EQ(c.method, trws ? LOCI_MAP_LABELLING_TRWS : LOCI_MAP_LABELLING_JUNCTION_TREE);
    EXPECT_EQ(c.exact, want.exact ? 1 : 0);
    EXPECT_NEAR(c.log_score, want.logScore, 1e-12);
    EXPECT_NEAR(c.gap, want.gap, 1e-12);
    EXPECT_EQ(static_cast<int>(c.stop), static_cast<int>(want.stop));
    for (size_t i = 0; i < areas.size(); ++i) EXPECT_EQ(labels[i], want.category.at(areas[i]));
    if (!trws) {
      EXPECT_EQ(c.stop, LOCI_STOP_EXACT);
      EXPECT_EQ(c.gap, 0.0);
      jtScore = c.log_score;
    } else {
      // Three areas in a chain: TRW-S is exact on a tree, so it certifies the optimum.
      EXPECT_EQ(c.exact, 1);
      EXPECT_EQ(c.stop, LOCI_STOP_CONVERGED);
      EXPECT_NEAR(c.log_score, jtScore, 1e-9 * std::max(1.0, std::abs(jtScore)));
      EXPECT_GE(c.gap, -1e-9);
    }

    std::vector<size_t> small(areas.size() - 1);
    EXPECT_EQ(loci_map_labelling_certified(m, small.data(), small.size(), &c), LOCI_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(loci_map_labelling_certified(m, labels.data(), labels.size(), nullptr), LOCI_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(loci_map_set_exact_map_max_clique_entries(m, 0.0), LOCI_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(loci_map_set_exact_map_max_clique_entries(m, std::nan("")), LOCI_ERR_INVALID_ARGUMENT);
    loci_map_free(m);
  }
}

}  // namespace
