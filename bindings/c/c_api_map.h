// The C API's map handle (loci_map.h), shared by the map and search entry points: the
// knowledge base and the conceptual map that refers to it.
#pragma once

#include "bindings/c/loci.h"
#include "kb/default/knowledge_base.h"
#include "map/conceptual_map.h"

struct loci_map {
  explicit loci_map(loci::KnowledgeBase k) : kb(std::move(k)), map(kb.knowledge()) {}
  loci::KnowledgeBase kb;  // before map: the map refers to it
  loci::ConceptualMap map;
};
