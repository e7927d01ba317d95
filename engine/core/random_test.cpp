#include "engine/core/random.h"

#include <gtest/gtest.h>

#include <set>

namespace hallway {
namespace {

TEST(Random, SameKeySameSequence) {
  Rng a(42, Stream::kLayout), b(42, Stream::kLayout);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.NextU64(), b.NextU64());
}

TEST(Random, KnownValuesAreStableAcrossMachines) {
  // Part of the determinism contract: these bits must never change.
  EXPECT_EQ(CounterHash(0, 0, 0), 3777882419325163568ULL);
  EXPECT_EQ(CounterHash(1, 1, 0), 6668454407690950123ULL);
  Rng r(1, 1);
  const std::uint64_t first = r.NextU64();
  EXPECT_EQ(first, CounterHash(1, 1, 0));
  EXPECT_NE(CounterHash(1, 1, 0), CounterHash(1, 2, 0));
  EXPECT_NE(CounterHash(1, 1, 0), CounterHash(2, 1, 0));
  EXPECT_NE(CounterHash(1, 1, 0), CounterHash(1, 1, 1));
}

TEST(Random, UniformMomentsAndRange) {
  Rng r(7, Stream::kTest);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12.0, 0.002);
}

TEST(Random, UniformIntCoversInclusiveRange) {
  Rng r(3, Stream::kTest);
  std::set<std::int64_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const auto x = r.UniformInt(-2, 3);
    ASSERT_GE(x, -2);
    ASSERT_LE(x, 3);
    seen.insert(x);
  }
  EXPECT_EQ(seen.size(), 6u);
}

TEST(Random, NormalMoments) {
  Rng r(11, Stream::kTest);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal(1.0, 2.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(sum2 / n - mean * mean, 4.0, 0.05);
}

TEST(Random, ForksAreIndependent) {
  Rng root(5, Stream::kMaterials);
  Rng a = root.Fork(1), b = root.Fork(2);
  int equal = 0;
  for (int i = 0; i < 100; ++i) equal += a.NextU64() == b.NextU64();
  EXPECT_EQ(equal, 0);
}

}  // namespace
}  // namespace hallway
