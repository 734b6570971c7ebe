// Properties of Steps 2-7 (proptests/README.md): each step only adds or only deletes
// edges as the paper says, the brute-force form equals the indexed form at
// every stage, and every stage is invariant under relabelling, exact
// translation, positive scaling and (without ties) exact rotation.
#include "generators.hpp"
#include "pipeline_runs.hpp"
#include "transforms.hpp"

#include <rapidcheck/catch.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace sdg;
using namespace sdg::proptest;

namespace {

bool subset(const Stage& a, const Stage& b) {
  return std::all_of(a.begin(), a.end(), [&](const auto& e) { return b.count(e.first) > 0; });
}

bool same_edges(const Stage& a, const Stage& b) {
  return a.size() == b.size() && subset(a, b);
}

// A generic shape: random samples with no exact ties between lengths or angles
// (with probability 1), unlike grids, collinear and cospherical sets.
rc::Gen<PointSetCase> generic_case(std::size_t max_size) {
  return rc::gen::apply(
      [](Shape shape, std::size_t size, std::uint64_t seed) {
        return PointSetCase{shape, size, seed, make_points(shape, size, seed)};
      },
      rc::gen::element(Shape::sphere, Shape::torus, Shape::plane, Shape::cylinder, Shape::blobs, Shape::pd_sphere,
                       Shape::pd_torus, Shape::pd_mobius),
      rc::gen::inRange<std::size_t>(4, max_size + 1), rc::gen::arbitrary<std::uint64_t>());
}

}  // namespace

TEST_CASE("Steps 2-7: what each step may change", "[proptest][steps]") {
  rc::prop("Steps 2, 5, 6, 7 only add edges, Step 4 only deletes, Step 3 changes no edge", [] {
    const PointSetCase c = *point_set_case(250);
    RC_PRE(distinct_points(c.points).size() >= 3);
    const Run run = run_by_input_index(c.points);
    RC_ASSERT(run.stages.size() == std::size_t(kFinalStage));
    const auto& s = run.stages;  // s[k-1] = SDG(k)
    RC_ASSERT(subset(s[0], s[1]));      // Step 2 adds
    RC_ASSERT(same_edges(s[1], s[2]));  // Step 3 classifies only
    RC_ASSERT(subset(s[3], s[2]));      // Step 4 deletes
    RC_ASSERT(subset(s[3], s[4]));      // Step 5 adds
    RC_ASSERT(subset(s[4], s[5]));      // Step 6 adds
    RC_ASSERT(subset(s[5], s[6]));      // Step 7 adds
    // An edge keeps the step that added it; a new edge records the step that added it.
    for (std::size_t k = 1; k < s.size(); ++k)
      for (const auto& [e, r] : s[k]) {
        const auto before = s[k - 1].find(e);
        if (before != s[k - 1].end())
          RC_ASSERT(r.step == before->second.step);
        else
          RC_ASSERT(r.step == int(k + 1));
      }
    // Every face's sides are edges of SDG(7).
    for (const FaceKey& f : run.faces) {
      RC_ASSERT(s[6].count(edge_key(f[0], f[1])) == 1u);
      RC_ASSERT(s[6].count(edge_key(f[1], f[2])) == 1u);
      RC_ASSERT(s[6].count(edge_key(f[0], f[2])) == 1u);
    }
  });
}

TEST_CASE("Steps 1-7: brute force equals indexed", "[proptest][brute]") {
  rc::prop("--brute gives the same SDG(1) .. SDG(7) and the same faces in the same order", [] {
    const PointSetCase c = *point_set_case(90);
    RC_PRE(distinct_points(c.points).size() >= 3);
    const Run indexed = run_by_input_index(c.points, false), brute = run_by_input_index(c.points, true);
    for (std::size_t k = 0; k < indexed.stages.size(); ++k) {
      RC_LOG() << "SDG(" << k + 1 << ")\n";
      RC_ASSERT(indexed.stages[k] == brute.stages[k]);
    }
    RC_ASSERT(indexed.faces == brute.faces);
  });
}

TEST_CASE("Steps 1-7: invariance", "[proptest][invariance]") {
  // make_point_set sorts the input, so this shows the canonical order works;
  // the next property shows that the steps do not depend on the order.
  rc::prop("permuting the input gives every stage and the mesh up to the relabelling", [] {
    const PointSetCase c = *point_set_case(250);
    RC_PRE(distinct_points(c.points).size() >= 3);
    std::vector<std::size_t> order(c.points.size());  // shuffled[i] = points[order[i]]
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::mt19937_64 engine(*rc::gen::arbitrary<std::uint64_t>());
    std::shuffle(order.begin(), order.end(), engine);
    std::vector<Point3> shuffled;
    for (std::size_t i : order) shuffled.push_back(c.points[i]);
    // Duplicates: the first occurrence keeps the index, so compare on distinct inputs only.
    RC_PRE(distinct_points(c.points).size() == c.points.size());
    const Run base = run_by_input_index(c.points), moved = run_by_input_index(shuffled);
    for (std::size_t k = 0; k < base.stages.size(); ++k) {
      RC_LOG() << "SDG(" << k + 1 << ")\n";
      RC_ASSERT(relabelled(moved.stages[k], order) == base.stages[k]);
    }
    RC_ASSERT(relabelled(moved.face_set(), order) == base.face_set());
  });

  // The steps themselves fed the points in another order (make_point_set not
  // called: indices are input positions, not the lexicographic order). Every
  // step orders by geometry and uses indices to break exact ties only, so on
  // tie-free samples (the rotation property below says which ties) every
  // stage and the face set are the same; the order of the faces may differ.
  rc::prop("the steps fed unsorted, shuffled points give every stage and the face set (tie-free samples)", [] {
    const PointSetCase c = *generic_case(200);
    RC_PRE(distinct_points(c.points).size() == c.points.size() && c.points.size() >= 3);
    RC_PRE(all_pair_lengths_distinct(c.points));
    std::vector<std::size_t> order(c.points.size());  // shuffled[i] = points[order[i]]
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::mt19937_64 engine(*rc::gen::arbitrary<std::uint64_t>());
    std::shuffle(order.begin(), order.end(), engine);
    std::vector<Point3> shuffled;
    for (std::size_t i : order) shuffled.push_back(c.points[i]);
    const Run base = run_by_input_index(c.points), unsorted = run_unsorted(shuffled);
    for (std::size_t k = 0; k < base.stages.size(); ++k) {
      RC_LOG() << "SDG(" << k + 1 << ")\n";
      RC_ASSERT(relabelled(unsorted.stages[k], order) == base.stages[k]);
    }
    RC_ASSERT(relabelled(unsorted.face_set(), order) == base.face_set());
  });

  rc::prop("exact translations and positive scalings give the same stages and faces (ties included)", [] {
    const PointSetCase c = *point_set_case(200);
    RC_PRE(distinct_points(c.points).size() >= 3);
    const Vector3 t{*small_rational(), *small_rational(), *small_rational()};
    Rational s = *small_rational();
    RC_PRE(s != 0);
    s = abs(s);
    const Run base = run_by_input_index(c.points);
    const Run shifted = run_by_input_index(translated(c.points, t)), grown = run_by_input_index(scaled(c.points, s));
    for (std::size_t k = 0; k < base.stages.size(); ++k) {
      RC_LOG() << "SDG(" << k + 1 << ")\n";
      RC_ASSERT(shifted.stages[k] == base.stages[k]);
      RC_ASSERT(grown.stages[k] == base.stages[k]);
    }
    // Same canonical order, so even the order of Step 7's faces is the same.
    RC_ASSERT(shifted.faces == base.faces);
    RC_ASSERT(grown.faces == base.faces);
  });

  // Steps 1-7 order by geometry only: Step 1 by edge length, Step 2 visits the
  // leaves by the length of their edge, Step 3 seeds paths shortest edge first,
  // Step 5 joins pairs by length, Step 6 visits edges by length, Step 7 by
  // angle; canonical indices break exact ties only (docs/spec/step2.md,
  // step6.md). Ties are excluded by a check: all squared distances between
  // the points are distinct (every length order above then has no tie). Ties
  // of midpoint distances (Step 6's nearest partner) or of angles (Step 7) are
  // not checked; on random six-decimal samples they do not occur.
  rc::prop("exact rotations of tie-free samples give every stage and the face set", [] {
    const PointSetCase c = *generic_case(150);
    RC_PRE(distinct_points(c.points).size() == c.points.size() && c.points.size() >= 3);
    RC_PRE(all_pair_lengths_distinct(c.points));
    const Rational w = *small_rational(), a = *small_rational(), b = *small_rational(), d = *small_rational();
    RC_PRE(w != 0 || a != 0 || b != 0 || d != 0);
    const Run base = run_by_input_index(c.points);
    const Run turned = run_by_input_index(rotated(c.points, rotation_from_quaternion(w, a, b, d)));
    for (std::size_t k = 0; k < base.stages.size(); ++k) {
      RC_LOG() << "SDG(" << k + 1 << ")\n";
      RC_ASSERT(turned.stages[k] == base.stages[k]);
    }
    RC_ASSERT(turned.face_set() == base.face_set());
  });
}
