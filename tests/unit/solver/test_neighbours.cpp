// The neighbour backends against the brute-force oracle (solver/neighbours.hpp): the sorted
// axis (1-D) and the k-d tree (any dimension, used for 2-D/3-D).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "relsph/solver/neighbours.hpp"

namespace relsph::solver {
namespace {

// Symmetric sets and gathers of the k-d tree equal the brute-force sets exactly (it filters by
// distance), with radii spanning a factor ~100 and a few particles on top of each other.
template <int D>
void check_tree(unsigned seed, std::size_t n, int threads) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 1.0);
  std::lognormal_distribution<double> rad(std::log(0.05), 0.8);
  std::vector<Vec<D>> x(n);
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) x[i][d] = pos(rng);
    radius[i] = rad(rng);
  }
  x[3] = x[2];  // coincident particles
  TreeNeighbours<D> nb;
  nb.build(x, n, threads);
  nb.build_symmetric(radius, n, threads);
  const auto oracle = brute_force_neighbours<D>(x, radius);
  for (std::size_t i = 0; i < n; ++i) {
    std::set<std::size_t> found;
    nb.for_each_symmetric(
        i, [&](std::size_t j) { EXPECT_TRUE(found.insert(j).second) << "twice: " << j; });
    EXPECT_EQ(found, std::set<std::size_t>(oracle[i].begin(), oracle[i].end())) << "particle " << i;
    std::set<std::size_t> gathered;
    nb.for_each(nb.gather(i, radius[i], {}, 0), [&](std::size_t j) { gathered.insert(j); });
    for (std::size_t j = 0; j < n; ++j) {
      EXPECT_EQ(gathered.count(j) == 1, (x[i] - x[j]).norm() <= radius[i]) << i << "," << j;
    }
  }
}

// The paths the solver takes: lists for the first `listed` particles only (ghosts have none),
// gathers wider than the lists (a traversal), and lists trimmed to smaller radii, which must
// equal lists made for those radii, entry for entry.
TEST(Neighbours, TreeListsServeGathersAndTrimToFreshLists) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> pos(0.0, 1.0);
  std::uniform_real_distribution<double> rad(0.03, 0.09);
  const std::size_t n = 600;
  const std::size_t listed = 450;
  std::vector<Vec<2>> x(n);
  std::vector<double> wide(n);
  std::vector<double> narrow(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = Vec<2>(pos(rng), pos(rng));
    wide[i] = rad(rng);
    narrow[i] = wide[i] / 1.2;
  }
  TreeNeighbours<2> trimmed;
  trimmed.build(x, n, 2);
  trimmed.build_symmetric(wide, listed, 2);
  for (std::size_t i = 0; i < listed; i += 7) {
    for (double factor : {0.5, 1.0, 1.5}) {  // 1.5: beyond the list, a traversal
      std::set<std::size_t> got;
      trimmed.for_each(trimmed.gather(i, factor * wide[i], {}, 1),
                       [&](std::size_t j) { got.insert(j); });
      std::set<std::size_t> want;
      for (std::size_t j = 0; j < n; ++j) {
        if ((x[i] - x[j]).norm() <= factor * wide[i]) want.insert(j);
      }
      EXPECT_EQ(got, want) << i << " at " << factor;
    }
  }
  EXPECT_TRUE(trimmed.lists_cover(narrow));
  trimmed.compact(narrow, 2);
  TreeNeighbours<2> fresh;
  fresh.build(x, n, 1);
  fresh.build_symmetric(narrow, listed, 1);
  for (std::size_t i = 0; i < listed; ++i) {
    std::vector<std::size_t> a;
    std::vector<std::size_t> b;
    trimmed.for_each_symmetric(i, [&](std::size_t j) { a.push_back(j); });
    fresh.for_each_symmetric(i, [&](std::size_t j) { b.push_back(j); });
    EXPECT_EQ(a, b) << "particle " << i;
  }
  EXPECT_FALSE(trimmed.lists_cover(wide));
}

TEST(Neighbours, TreeEqualsBruteForceInOneTwoAndThreeDimensions) {
  check_tree<1>(11, 300, 1);
  check_tree<2>(12, 500, 2);
  check_tree<3>(13, 400, 2);
  check_tree<3>(14, 5, 1);  // fewer particles than a leaf
}

// Sets of more than kTaskMinimum (8192) particles build their upper subtrees as OpenMP tasks,
// two threads at a time here. Clustered positions (a dense ball in a sparse box) make the halves
// of each split unequal in extent. Every 11th particle's symmetric set and gather must equal the
// brute-force sets, and the tree built on one thread must give the same lists, entry for entry.
TEST(Neighbours, TreeBuiltInTasksEqualsBruteForce) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> pos(0.0, 1.0);
  std::normal_distribution<double> ball(0.5, 0.05);
  std::lognormal_distribution<double> rad(std::log(0.03), 0.6);
  const std::size_t n = 24000;
  std::vector<Vec<3>> x(n);
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool dense = i % 3 == 0;
    for (int d = 0; d < 3; ++d) x[i][d] = dense ? ball(rng) : pos(rng);
    radius[i] = dense ? 0.2 * rad(rng) : rad(rng);
  }
  TreeNeighbours<3> tasks;
  tasks.build(x, n, 2);
  tasks.build_symmetric(radius, n, 2);
  TreeNeighbours<3> serial;
  serial.build(x, n, 1);
  serial.build_symmetric(radius, n, 1);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; i += 11) {
    std::set<std::size_t> want;
    std::set<std::size_t> want_gather;
    for (std::size_t j = 0; j < n; ++j) {
      const double r = (x[i] - x[j]).norm();
      if (r <= std::max(radius[i], radius[j])) want.insert(j);
      if (r <= radius[i]) want_gather.insert(j);
    }
    std::vector<std::size_t> a;
    std::vector<std::size_t> b;
    tasks.for_each_symmetric(i, [&](std::size_t j) { a.push_back(j); });
    serial.for_each_symmetric(i, [&](std::size_t j) { b.push_back(j); });
    ASSERT_EQ(std::set<std::size_t>(a.begin(), a.end()), want) << "particle " << i;
    ASSERT_EQ(a.size(), want.size()) << "particle " << i << ": a neighbour listed twice";
    ASSERT_EQ(a, b) << "particle " << i;
    std::set<std::size_t> gathered;
    tasks.for_each(tasks.gather(i, radius[i], {}, 0), [&](std::size_t j) { gathered.insert(j); });
    ASSERT_EQ(gathered, want_gather) << "particle " << i;
    pairs += a.size();
  }
  EXPECT_GT(pairs, 10 * (n / 11));  // the sets are not trivially small
}

template <int D>
void check_random_set(unsigned seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 1.0);
  std::lognormal_distribution<double> rad(std::log(0.02), 0.8);  // radii spanning a factor ~100
  std::vector<Vec<D>> x(n);
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) x[i][d] = pos(rng);
    radius[i] = rad(rng);
  }
  SortedAxisNeighbours<D> nb;
  nb.build(x, n);
  nb.build_symmetric(radius, n);
  const auto oracle = brute_force_neighbours<D>(x, radius);
  for (std::size_t i = 0; i < n; ++i) {
    std::set<std::size_t> found;
    nb.for_each(nb.symmetric(i), [&](std::size_t j) { found.insert(j); });
    for (std::size_t j : oracle[i]) {
      ASSERT_TRUE(found.count(j)) << "pair " << i << "," << j << " missing";
    }
    if constexpr (D == 1) {
      // In 1-D the range is exactly the neighbour set: every candidate is within reach of
      // some particle of the hull, and the hull is tight on both ends.
      const IndexRange r = nb.symmetric(i);
      const auto near = [&](std::size_t k) {
        const std::size_t j = nb.particle(k);
        return std::abs(x[i][0] - x[j][0]) <= std::max(radius[i], radius[j]);
      };
      EXPECT_TRUE(near(r.lo));
      EXPECT_TRUE(near(r.hi - 1));
    }
    // Gather ranges: exactly the particles within radius_i along x.
    std::set<std::size_t> gathered;
    nb.for_each(nb.gather(i, radius[i]), [&](std::size_t j) { gathered.insert(j); });
    for (std::size_t j = 0; j < n; ++j) {
      EXPECT_EQ(gathered.count(j) == 1, std::abs(x[i][0] - x[j][0]) <= radius[i]);
    }
  }
}

TEST(Neighbours, SortedAxisEqualsBruteForceOnRandomSets) {
  check_random_set<1>(1, 300);
  check_random_set<1>(2, 1000);
}

TEST(Neighbours, RebuildAfterSmallMotionKeepsOrder) {
  std::vector<Vec<1>> x(50);
  for (std::size_t i = 0; i < x.size(); ++i) x[i][0] = 0.1 * static_cast<double>(x.size() - i);
  SortedAxisNeighbours<1> nb;
  nb.build(x, x.size());
  std::swap(x[10], x[11]);
  x[3][0] += 0.35;  // jumps over three neighbours
  nb.build(x, x.size());
  for (std::size_t k = 1; k < x.size(); ++k) EXPECT_LE(nb.key(k - 1), nb.key(k));
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(nb.particle(nb.position(i)), i);
}

}  // namespace
}  // namespace relsph::solver
