#include "sdg/defs/def4_almost_parallel.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace sdg;

namespace {
const Rational kHair(1, 1000000000);
}  // namespace

TEST_CASE("Definition 4: the smaller angle must be below 30 degrees, strictly", "[def4]") {
  const Params params;
  const Def4 def(params);
  // No rational pair encloses 30° exactly (tan 30° is irrational): atan 0.57 and atan 0.58
  // bracket it; the exact boundary is tested at 60° with the threshold changed.
  CHECK(almost_parallel({1, 0, 0}, {1, 0, 0}, def));
  CHECK(almost_parallel({1, 0, 0}, {-1, 0, 0}, def));            // undirected: 180° is parallel
  CHECK(almost_parallel({1, 0, 0}, {1, Rational(57, 100), 0}, def));   // atan 0.57 ≈ 29.7°
  CHECK_FALSE(almost_parallel({1, 0, 0}, {1, Rational(58, 100), 0}, def));  // ≈ 30.1°
  CHECK(almost_parallel({1, 0, 0}, {-1, Rational(57, 100), 0}, def));  // ≈ 150.3°
  CHECK_FALSE(almost_parallel({1, 0, 0}, {-1, Rational(58, 100), 0}, def));
  CHECK_FALSE(almost_parallel({1, 0, 0}, {0, 1, 0}, def));
  CHECK_FALSE(almost_parallel({0, 0, 0}, {1, 0, 0}, def));
  Params sixty;
  sixty.almost_parallel_classifier_anglemax = 60;
  const Def4 def60(sixty);
  CHECK_FALSE(almost_parallel({1, 1, 0}, {1, 0, 1}, def60));     // exactly 60°: not "below"
  CHECK_FALSE(almost_parallel({1, 1, 0}, {-1, 0, -1}, def60));   // exactly 120°
  CHECK(almost_parallel({1, 1, 0}, {1, kHair, 1}, def60));       // a hair below 60°
}

TEST_CASE("Definition 4 filtered: whenever the intervals decide, they agree with the exact test", "[def4]") {
  const Params params;
  const Def4 def(params);
  std::mt19937_64 engine(4);
  auto coordinate = [&] { return Rational(long(engine() % 2001) - 1000, 100); };
  std::size_t decided = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vector3 u{coordinate(), coordinate(), coordinate()};
    // v near u (or -u) half of the time, so that both answers occur often.
    Vector3 v{coordinate(), coordinate(), coordinate()};
    if (i % 2 == 0) v = {u.x * 3 + v.x / 8, u.y * 3 + v.y / 8, u.z * 3 + v.z / 8};
    const Point3 o{0, 0, 0}, a{u.x, u.y, u.z}, b{v.x, v.y, v.z};
    const std::optional<bool> filtered = almost_parallel_filtered(SegmentEnclosure(o, a), SegmentEnclosure(o, b), def);
    if (!filtered) continue;
    ++decided;
    CHECK(*filtered == almost_parallel(u, v, def));
  }
  CHECK(decided > 2900);
  // A zero vector, and an enclosure of the exact 60° boundary, stay undecided.
  const Point3 o{0, 0, 0};
  CHECK_FALSE(almost_parallel_filtered(SegmentEnclosure(o, o), SegmentEnclosure(o, {1, 0, 0}), def));
  Params sixty;
  sixty.almost_parallel_classifier_anglemax = 60;
  CHECK_FALSE(almost_parallel_filtered(SegmentEnclosure(o, {1, 1, 0}), SegmentEnclosure(o, {1, 0, 1}), Def4(sixty)));
}
