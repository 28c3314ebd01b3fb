#include "geometry/qhull_runner.h"

#include <cstdio>
#include <memory>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace loci {
namespace {

// Qhull insists on an error stream; its text is not needed (failures become ok = false).
std::FILE* nullStream() {
  static std::FILE* f = std::fopen("/dev/null", "w");
  return f != nullptr ? f : stderr;
}

QhullResult run(int dim, std::vector<double> coords, const std::string& command, bool keepVertices) {
  QhullResult out;
  const int n = static_cast<int>(coords.size()) / dim;
  qhT qhStorage;
  qhT* qh = &qhStorage;
  qh_zero(qh, nullStream());
  std::string cmd = command;
  const int exitcode = qh_new_qhull(qh, dim, n, coords.data(), False, cmd.data(), nullptr, nullStream());
  if (exitcode == 0) {
    facetT* facet;
    vertexT* vertex;
    vertexT** vertexp;
    if (keepVertices) {
      FORALLvertices { out.vertices.emplace_back(vertex->point[0], vertex->point[1], vertex->point[2]); }
    }
    FORALLfacets {
      QhullFacet f;
      f.normal = Eigen::Vector3d(facet->normal[0], facet->normal[1], facet->normal[2]);
      f.offset = facet->offset;
      if (keepVertices) {
        FOREACHvertex_(facet->vertices) { f.vertices.emplace_back(vertex->point[0], vertex->point[1], vertex->point[2]); }
      }
      out.facets.push_back(std::move(f));
    }
    out.ok = true;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return out;
}

}  // namespace

QhullResult qhullHull(const std::vector<double>& coords, const std::string& options) {
  return run(3, coords, "qhull " + options, true);
}

QhullResult qhullHalfspaces(const std::vector<double>& halfspaces, const Eigen::Vector3d& interior) {
  char feasible[128];
  std::snprintf(feasible, sizeof feasible, "H%.17g,%.17g,%.17g", interior.x(), interior.y(), interior.z());
  return run(4, halfspaces, std::string("qhull ") + feasible, false);
}

}  // namespace loci
