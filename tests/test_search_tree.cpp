#include <catch2/catch.hpp>

#include <cmath>

#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/search_tree.h"

using namespace hp;

TEST_CASE("bucketed nearest and radius queries give the linear scan's answers", "[search_tree]") {
  Rng rng(17);
  for (double bucket : {0.5, 3.0, 40.0}) {
    SearchTree tree;
    tree.reset({0, 0}, bucket);
    std::vector<Vec2> points{{0, 0}};
    for (int k = 1; k < 400; ++k) {
      // Points on a coarse lattice, so that exact ties happen.
      const Vec2 p{static_cast<double>(rng.between(-20, 20)), static_cast<double>(rng.between(-20, 20))};
      tree.add(p, static_cast<int>(rng.below(points.size())), 0.0);
      points.push_back(p);
    }
    for (int q = 0; q < 300; ++q) {
      const Vec2 x{rng.uniform() * 80 - 40, rng.uniform() * 80 - 40};
      int best = 0;
      for (int k = 1; k < static_cast<int>(points.size()); ++k)
        if (dot(points[k] - x, points[k] - x) < dot(points[best] - x, points[best] - x)) best = k;
      CHECK(tree.nearest(x) == best);
      const double radius = rng.uniform() * 10;
      std::vector<int> inside;
      for (int k = 0; k < static_cast<int>(points.size()); ++k)
        if (dot(points[k] - x, points[k] - x) <= radius * radius) inside.push_back(k);
      CHECK(tree.within(x, radius) == inside);
    }
    // Lattice queries: ties between equally near nodes go to the lowest index.
    const Vec2 on{3.5, 0.0};
    int best = 0;
    for (int k = 1; k < static_cast<int>(points.size()); ++k)
      if (dot(points[k] - on, points[k] - on) < dot(points[best] - on, points[best] - on)) best = k;
    CHECK(tree.nearest(on) == best);
  }
}

TEST_CASE("nearest queries far from a tree down a long corridor give the linear scan's answers", "[search_tree]") {
  // A tree along the first 3 km of a 10 km corridor, on 5 m buckets, asked from anywhere in the
  // corridor and beside it: the fine rings, the coarse ones and the scan of every node all answer.
  Rng rng(23);
  SearchTree tree;
  tree.reset({0, 0}, 5.0);
  std::vector<Vec2> points{{0, 0}};
  for (int k = 1; k < 3000; ++k) {
    const Vec2 p{std::round(rng.uniform() * 3000.0), std::round(rng.uniform() * 40.0 - 20.0)};
    tree.add(p, static_cast<int>(rng.below(points.size())), 0.0);
    points.push_back(p);
    if (k % 100 != 0) continue;
    for (int q = 0; q < 20; ++q) {
      const Vec2 x{std::round(rng.uniform() * 10000.0), std::round(rng.uniform() * 600.0 - 300.0)};
      int best = 0;
      for (int j = 1; j < static_cast<int>(points.size()); ++j)
        if (dot(points[j] - x, points[j] - x) < dot(points[best] - x, points[best] - x)) best = j;
      CHECK(tree.nearest(x) == best);
    }
  }
}
