// The C API over the conceptual map (loci_map.h).
#include <memory>
#include <string>
#include <vector>

#include "bindings/c/c_api_guard.h"
#include "bindings/c/c_api_map.h"
#include "bindings/c/loci.h"
#include "engine/base/json_file.h"
#include "kb/instance/instance_json.h"
#include "kb/default/knowledge_base.h"
#include "map/conceptual_map.h"

using loci::capi::guarded;
using loci::capi::requireNonNull;

namespace {

void requireCapacity(size_t capacity, size_t needed) {
  if (capacity < needed)
    throw loci::InvalidArgument("capacity " + std::to_string(capacity) + " is below the " + std::to_string(needed) +
                                " entries needed");
}

loci_stop_reason stopReason(loci::StopReason r) {
  switch (r) {
    case loci::StopReason::Exact: return LOCI_STOP_EXACT;
    case loci::StopReason::Converged: return LOCI_STOP_CONVERGED;
    case loci::StopReason::IterationLimit: return LOCI_STOP_ITERATION_LIMIT;
    case loci::StopReason::TimeLimit: return LOCI_STOP_TIME_LIMIT;
    case loci::StopReason::Oscillation: return LOCI_STOP_OSCILLATION;
    case loci::StopReason::BoundStalled: return LOCI_STOP_BOUND_STALLED;
  }
  throw loci::Error("unknown stop reason");
}

loci_map_labelling_method labellingMethod(const std::string& method) {
  if (method == "jt") return LOCI_MAP_LABELLING_JUNCTION_TREE;
  if (method == "trws") return LOCI_MAP_LABELLING_TRWS;
  throw loci::Error("unknown MAP labelling method '" + method + "'");
}

}  // namespace

extern "C" {

loci_status loci_map_new(const char* const* kb_files, size_t num_files, loci_map** out) {
  return guarded([&] {
    requireNonNull(out, "out");
    requireNonNull(kb_files, "kb_files");
    std::vector<std::string> files;
    for (size_t i = 0; i < num_files; ++i) {
      requireNonNull(kb_files[i], "knowledge file name");
      files.emplace_back(kb_files[i]);
    }
    *out = new loci_map(loci::KnowledgeBase::load(files));
  });
}

void loci_map_free(loci_map* m) { delete m; }

loci_status loci_map_apply_json(loci_map* m, const char* instance_json, double* out_ms) {
  return guarded([&] {
    requireNonNull(m, "map");
    requireNonNull(instance_json, "instance_json");
    const nlohmann::json j = loci::parseJsonText(instance_json, "<instances>", "instance document");
    const auto updates = loci::readInstanceUpdates(j, &m->map.knowledge(), &m->map.state().instance());
    const loci::UpdateReport r = m->map.applyAll(updates);
    if (out_ms) *out_ms = r.milliseconds;
  });
}

size_t loci_map_num_areas(const loci_map* m) { return m ? m->map.areas().size() : 0; }

loci_status loci_map_area_ids(const loci_map* m, uint32_t* out, size_t capacity) {
  return guarded([&] {
    requireNonNull(m, "map");
    requireNonNull(out, "out");
    const auto areas = m->map.areas();
    requireCapacity(capacity, areas.size());
    for (size_t i = 0; i < areas.size(); ++i) out[i] = areas[i];
  });
}

size_t loci_map_num_categories(const loci_map* m) { return m ? m->map.knowledge().numCategories() : 0; }

const char* loci_map_category_name(const loci_map* m, size_t c) {
  if (!m || c >= m->map.knowledge().numCategories()) return nullptr;
  return m->map.knowledge().categories()[c].c_str();
}

loci_status loci_map_category_belief(const loci_map* m, uint32_t area, double* out, size_t capacity) {
  return guarded([&] {
    requireNonNull(m, "map");
    requireNonNull(out, "out");
    const std::vector<double> b = m->map.categoryBelief(area);
    requireCapacity(capacity, b.size());
    for (size_t i = 0; i < b.size(); ++i) out[i] = b[i];
  });
}

loci_status loci_map_presence(const loci_map* m, uint32_t area, const char* object_class, double* out) {
  return guarded([&] {
    requireNonNull(m, "map");
    requireNonNull(object_class, "object_class");
    requireNonNull(out, "out");
    *out = m->map.presence(area, object_class);
  });
}

loci_status loci_map_presence_given_category(const loci_map* m, const char* object_class, const char* category,
                                             double* out) {
  return guarded([&] {
    requireNonNull(m, "map");
    requireNonNull(object_class, "object_class");
    requireNonNull(category, "category");
    requireNonNull(out, "out");
    *out = m->map.presenceGivenCategory(object_class, category);
  });
}

loci_status loci_map_labelling(const loci_map* m, size_t* out, size_t capacity) {
  return guarded([&] {
    requireNonNull(m, "map");
    requireNonNull(out, "out");
    const auto areas = m->map.areas();
    requireCapacity(capacity, areas.size());
    const loci::MapLabelling l = m->map.mapLabelling();
    for (size_t i = 0; i < areas.size(); ++i) out[i] = l.category.at(areas[i]);
  });
}

loci_status loci_map_labelling_certified(const loci_map* m, size_t* out, size_t capacity,
                                         loci_map_certificate* out_certificate) {
  return guarded([&] {
    requireNonNull(m, "map");
    requireNonNull(out, "out");
    requireNonNull(out_certificate, "out_certificate");
    const auto areas = m->map.areas();
    requireCapacity(capacity, areas.size());
    const loci::MapLabelling l = m->map.mapLabelling();
    loci_map_certificate c;
    c.method = labellingMethod(l.method);
    c.exact = l.exact ? 1 : 0;
    c.log_score = l.logScore;
    c.gap = l.gap;
    c.stop = stopReason(l.stop);
    for (size_t i = 0; i < areas.size(); ++i) out[i] = l.category.at(areas[i]);
    *out_certificate = c;
  });
}

loci_status loci_map_set_exact_map_max_clique_entries(loci_map* m, double max_clique_entries) {
  return guarded([&] {
    requireNonNull(m, "map");
    m->map.setExactMapMaxCliqueEntries(max_clique_entries);
  });
}

}  // extern "C"
