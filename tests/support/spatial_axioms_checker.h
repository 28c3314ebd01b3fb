// Independent evaluator of the twelve spatial axioms, eqs. (3)-(14) of the reference
// (issue 3, "Spatial axioms"), for tests. It knows nothing of grounding or factor graphs:
// it takes truth values of On, In and On_t over all ordered pairs and checks each axiom
// literally, reporting every failing binding.
//
// Conventions (issue 3/4): quantifiers range over all objects, equal ones included;
// atoms with equal arguments are false (checked as part of (3)/(4), and On(x,x) is
// caught by (5)+(3)); base objects are never the first argument of a relation (reported
// as axiom 0) and are exempt from (10) and (11); (12)-(14) compare two distinct
// landmarks y != z.
//   (3)  On_t(x,y) -> !On_t(y,x)             (4)  In(x,y) -> !In(y,x)
//   (5)  On(x,y) -> On_t(x,y)                (6)  On_t(x,y) & On_t(y,z) -> On_t(x,z)
//   (7)  In(x,y) & In(y,z) -> In(x,z)        (8)  On_t(x,y) & In(y,z) -> In(x,z)
//   (9)  In(x,y) & On_t(y,z) -> On_t(x,z)
//   (10) On_t(x,y) -> On(x,y) | exists z. (On(x,z) & On_t(z,y)) | (In(x,z) & On_t(z,y))
//   (11) exists y. On_t(x,y) | In(x,y)
//   (12) On(x,y) & y != z -> !On(x,z)
//   (13) On_t(x,y) & On_t(x,z) & y != z -> On_t(y,z) | On_t(z,y)
//   (14) In(x,y) & In(x,z) & y != z -> In(y,z) | In(z,y)
#pragma once

#include <cstddef>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace loci::testing {

// Truth values over n objects; on[x][y] is On(x, y), etc.
struct AxiomWorld {
  std::vector<bool> base;
  std::vector<std::vector<bool>> on, in, ont;

  explicit AxiomWorld(std::size_t n = 0)
      : base(n, false), on(n, std::vector<bool>(n, false)), in(on), ont(on) {}
  std::size_t size() const { return base.size(); }
};

struct AxiomViolation {
  int axiom = 0;                  // 3..14; 0: a base object as first argument
  std::vector<std::size_t> binding;  // x, y (, z) as the axiom quantifies them

  std::string describe() const {
    std::ostringstream os;
    os << "axiom (" << axiom << ")";
    const char* names[] = {"x", "y", "z"};
    for (std::size_t i = 0; i < binding.size(); ++i) os << (i ? ", " : " with ") << names[i] << "=" << binding[i];
    return os.str();
  }
};

inline std::vector<AxiomViolation> checkSpatialAxioms(const AxiomWorld& w) {
  const std::size_t n = w.size();
  std::vector<AxiomViolation> out;
  auto fail = [&](int axiom, std::vector<std::size_t> b) { out.push_back(AxiomViolation{axiom, std::move(b)}); };
  const auto& On = w.on;
  const auto& In = w.in;
  const auto& Ont = w.ont;

  for (std::size_t x = 0; x < n; ++x) {
    if (!w.base[x]) continue;
    for (std::size_t y = 0; y < n; ++y)
      if (On[x][y] || In[x][y] || Ont[x][y]) fail(0, {x, y});
  }
  for (std::size_t x = 0; x < n; ++x)
    for (std::size_t y = 0; y < n; ++y) {
      if (Ont[x][y] && Ont[y][x]) fail(3, {x, y});
      if (In[x][y] && In[y][x]) fail(4, {x, y});
      if (On[x][y] && !Ont[x][y]) fail(5, {x, y});
      for (std::size_t z = 0; z < n; ++z) {
        if (Ont[x][y] && Ont[y][z] && !Ont[x][z]) fail(6, {x, y, z});
        if (In[x][y] && In[y][z] && !In[x][z]) fail(7, {x, y, z});
        if (Ont[x][y] && In[y][z] && !In[x][z]) fail(8, {x, y, z});
        if (In[x][y] && Ont[y][z] && !Ont[x][z]) fail(9, {x, y, z});
      }
    }
  for (std::size_t x = 0; x < n; ++x) {
    if (w.base[x]) continue;  // exempt from (10) and (11)
    for (std::size_t y = 0; y < n; ++y) {
      if (!Ont[x][y] || On[x][y]) continue;
      bool supported = false;
      for (std::size_t z = 0; z < n && !supported; ++z) supported = (On[x][z] || In[x][z]) && Ont[z][y];
      if (!supported) fail(10, {x, y});
    }
    bool hasSupport = false;
    for (std::size_t y = 0; y < n && !hasSupport; ++y) hasSupport = Ont[x][y] || In[x][y];
    if (!hasSupport) fail(11, {x});
  }
  for (std::size_t x = 0; x < n; ++x)
    for (std::size_t y = 0; y < n; ++y)
      for (std::size_t z = 0; z < n; ++z) {
        if (y == z) continue;
        if (On[x][y] && On[x][z]) fail(12, {x, y, z});
        if (Ont[x][y] && Ont[x][z] && !Ont[y][z] && !Ont[z][y]) fail(13, {x, y, z});
        if (In[x][y] && In[x][z] && !In[y][z] && !In[z][y]) fail(14, {x, y, z});
      }
  return out;
}

inline bool satisfiesSpatialAxioms(const AxiomWorld& w) { return checkSpatialAxioms(w).empty(); }

inline std::ostream& operator<<(std::ostream& os, const AxiomViolation& v) { return os << v.describe(); }

}  // namespace loci::testing
