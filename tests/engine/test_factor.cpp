#include "engine/graph/factor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "engine/base/error.h"

namespace loci {
namespace {

// a(x0, x1) with x0 fastest, and b(x1, x2).
Factor makeA() { return Factor({0, 1}, {2, 3}, {1, 2, 3, 4, 5, 6}); }
Factor makeB() { return Factor({1, 2}, {3, 2}, {0.5, 1, 2, 0, 3, 1}); }

TEST(Factor, ConstructorPermutesUnsortedScope) {
  // Same table as makeA but listed with x1 fastest.
  Factor f({1, 0}, {3, 2}, {1, 3, 5, 2, 4, 6});
  EXPECT_TRUE(f.equals(makeA(), 0.0)) << f << makeA();
}

TEST(Factor, ProductMatchesPointwiseDefinition) {
  const Factor a = makeA(), b = makeB();
  const Factor p = a * b;
  ASSERT_EQ(p.vars(), (std::vector<VarId>{0, 1, 2}));
  for (std::size_t x0 = 0; x0 < 2; ++x0)
    for (std::size_t x1 = 0; x1 < 3; ++x1)
      for (std::size_t x2 = 0; x2 < 2; ++x2) {
        const std::size_t s3[] = {x0, x1, x2}, sa[] = {x0, x1}, sb[] = {x1, x2};
        EXPECT_DOUBLE_EQ(p[p.index(s3)], a[a.index(sa)] * b[b.index(sb)]);
      }
}

TEST(Factor, SumAndMaxMarginals) {
  const Factor a = makeA();
  const Factor m1 = a.sumMarginal({1});
  EXPECT_TRUE(m1.equals(Factor({1}, {3}, {3, 7, 11}), 1e-15)) << m1;
  const Factor m0 = a.maxMarginal({0});
  EXPECT_TRUE(m0.equals(Factor({0}, {2}, {5, 6}), 1e-15)) << m0;
  EXPECT_DOUBLE_EQ(a.sumMarginal({}).values()[0], 21.0);
}

TEST(Factor, LogSpaceAgreesWithLinear) {
  const Factor a = makeA(), b = makeB();
  const Factor lin = (a * b).sumMarginal({0});
  const Factor lg = (a.toLog() * b.toLog()).sumMarginal({0});
  EXPECT_TRUE(lg.toLinear().equals(lin, 1e-12)) << lg.toLinear() << lin;
  EXPECT_NEAR((a * b).toLog().total(), std::log((a * b).total()), 1e-12);
}

TEST(Factor, HardZerosStayFiniteInLogSpace) {
  Factor z({0}, {2}, {0.0, 0.0});
  const Factor lz = z.toLog();
  EXPECT_EQ(lz.total(), -std::numeric_limits<double>::infinity());
  EXPECT_FALSE(std::isnan(lz.sumMarginal({}).values()[0]));
  EXPECT_THROW(z.normalized(), ZeroMass);
  EXPECT_THROW(lz.normalized(), ZeroMass);
}

TEST(Factor, ReduceKeepsTheSlice) {
  const Factor a = makeA();
  const Factor r = a.reduce(1, 2);
  EXPECT_TRUE(r.equals(Factor({0}, {2}, {5, 6}), 0.0)) << r;
  const Factor r0 = a.reduce(0, 1);
  EXPECT_TRUE(r0.equals(Factor({1}, {3}, {2, 4, 6}), 0.0)) << r0;
  EXPECT_THROW(a.reduce(1, 3), InvalidArgument);
  EXPECT_THROW(a.reduce(7, 0), InvalidArgument);
}

TEST(Factor, DivisionUndoesProduct) {
  const Factor a = makeA();
  const Factor m = Factor({1}, {3}, {2, 0, 4});
  const Factor q = (a * m) / m;
  // Entries where m = 0 become 0 (0/0 = 0).
  for (std::size_t x0 = 0; x0 < 2; ++x0)
    for (std::size_t x1 = 0; x1 < 3; ++x1) {
      const std::size_t s[] = {x0, x1};
      EXPECT_DOUBLE_EQ(q[q.index(s)], x1 == 1 ? 0.0 : a[a.index(s)]);
    }
}

TEST(Factor, RejectsBadTables) {
  EXPECT_THROW(Factor({0, 1}, {2, 2}, {1, 2, 3}), InvalidArgument);
  EXPECT_THROW(Factor({0, 0}, {2, 2}, {1, 2, 3, 4}), InvalidArgument);
  EXPECT_THROW(Factor({0}, {2}, {1, -1}), InvalidArgument);
  EXPECT_THROW(Factor({0}, {2}, {1, std::nan("")}), InvalidArgument);
  EXPECT_THROW(makeA() * makeA().toLog(), InvalidArgument);
}

TEST(Factor, PrintsItself) {
  std::ostringstream os;
  makeA().print(os, "a");
  EXPECT_NE(os.str().find("a: Factor(linear) over {0:2, 1:3}"), std::string::npos) << os.str();
  EXPECT_NE(os.str().find("(1,2) 6"), std::string::npos) << os.str();
}

TEST(Factor, EqualsUsesTolerance) {
  Factor a = makeA(), b = makeA();
  b[3] += 1e-7;
  EXPECT_FALSE(a.equals(b, 1e-9));
  EXPECT_TRUE(a.equals(b, 1e-6));
}

}  // namespace
}  // namespace loci
