/* loci C API, the conceptual map: load stacked knowledge files, feed instance JSON
 * (docs/map-instances-json.md; a later document may refer to earlier places), query the
 * beliefs a planner needs. Included by loci.h; same conventions (status codes,
 * loci_last_error()). */
#ifndef LOCI_MAP_C_API_H
#define LOCI_MAP_C_API_H

#include <stddef.h>
#include <stdint.h>

#include "bindings/c/loci.h" /* loci_status */

#ifdef __cplusplus
extern "C" {
#endif

typedef struct loci_map loci_map;

/* kb_files: num_files knowledge YAML paths, the generic one first; later ones override. */
loci_status loci_map_new(const char* const* kb_files, size_t num_files, loci_map** out);
void loci_map_free(loci_map* m);
/* Applies one instance document as one update; out_ms (may be NULL) gets its latency. */
loci_status loci_map_apply_json(loci_map* m, const char* instance_json, double* out_ms);

size_t loci_map_num_areas(const loci_map* m);
/* The area ids, ascending, into out[0..num_areas-1]. */
loci_status loci_map_area_ids(const loci_map* m, uint32_t* out, size_t capacity);
size_t loci_map_num_categories(const loci_map* m);
/* The name of category c, or NULL when c is out of range. */
const char* loci_map_category_name(const loci_map* m, size_t c);
/* P(category(area)) into out[0..num_categories-1]. */
loci_status loci_map_category_belief(const loci_map* m, uint32_t area, double* out, size_t capacity);
/* P(at least one object of the class in the area). */
loci_status loci_map_presence(const loci_map* m, uint32_t area, const char* object_class, double* out);
/* P(at least one object of the class | category), from the knowledge. */
loci_status loci_map_presence_given_category(const loci_map* m, const char* object_class, const char* category,
                                             double* out);
/* The MAP category index of every area, in the order of loci_map_area_ids. */
loci_status loci_map_labelling(const loci_map* m, size_t* out, size_t capacity);

/* How the MAP labelling was found (docs/conceptual-map.md, "The MAP labelling"). */
typedef enum {
  LOCI_MAP_LABELLING_JUNCTION_TREE = 0, /* exact */
  LOCI_MAP_LABELLING_TRWS = 1           /* TRW-S: exact when its gap closed */
} loci_map_labelling_method;

typedef struct {
  loci_map_labelling_method method;
  int exact;        /* 1 when the labelling is proven optimal */
  double log_score; /* of the labelling on the category graph */
  double gap;       /* TRW-S: its upper bound minus log_score; 0 for the junction tree */
  loci_stop_reason stop; /* why TRW-S stopped; LOCI_STOP_EXACT for the junction tree */
} loci_map_certificate;

/* loci_map_labelling and its certificate from the same run. */
loci_status loci_map_labelling_certified(const loci_map* m, size_t* out, size_t capacity,
                                         loci_map_certificate* out_certificate);
/* The junction tree gives the labelling while its largest clique table stays below
 * max_clique_entries (default 1e6), else TRW-S; 1 forces TRW-S. Must be positive. */
loci_status loci_map_set_exact_map_max_clique_entries(loci_map* m, double max_clique_entries);

#ifdef __cplusplus
}
#endif

#endif
