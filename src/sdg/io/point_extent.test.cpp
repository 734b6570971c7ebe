#include "sdg/io/point_extent.hpp"

#include "sdg/pipeline.hpp"
#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

namespace sdg {
namespace {

// Every decision of a run without its display values (which carry lengths).
std::vector<std::string> decisions(const Trace& trace) {
  std::vector<std::string> out;
  for (const Decision& d : trace.decisions()) {
    std::string line = std::to_string(d.step) + ' ' + d.rule + (d.accepted ? " +" : " -") + witness_kind_name(d.witness_kind);
    for (std::size_t i : d.candidate) line += ' ' + std::to_string(i);
    line += " |";
    for (std::size_t i : d.witness) line += ' ' + std::to_string(i);
    out.push_back(line + ' ' + d.note);
  }
  return out;
}

struct Run {
  std::vector<Face> faces;
  std::vector<std::string> decisions;
};

Run run(const PointSet& points, bool rescale) {
  const Params params;
  Trace trace(true);
  Context context{points, params};
  context.rescale = rescale;
  PipelineResult result = run_pipeline(context, kFinalStage, trace);
  return {result.faces, decisions(trace)};
}

Rational power_of_two(long k) {
  Rational r(1);
  if (k >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), mp_bitcnt_t(k));
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), mp_bitcnt_t(-k));
  return r;
}

}  // namespace

TEST_CASE("Scaling a sphere by 2^k changes no decision, scaled inside or not", "[io][scale]") {
  testing::RandomPoints random(11);
  // 160 points: the unscaled exact runs on 2^-700 and 2^1000 are the slow part
  // (300 points took 288 s of a 300 s limit on a loaded 2-core machine).
  const PointSet unit = make_point_set(random.sphere(160), "sphere");
  const Run reference = run(unit, false);
  REQUIRE(!reference.faces.empty());
  for (long k : {-700L, -65L, 30L, 1000L}) {
    CAPTURE(k);
    const PointSet scaled = scaled_point_set(unit, power_of_two(k));
    const Run unscaled_run = run(scaled, false);  // the exact arithmetic on the huge or tiny numbers
    CHECK(unscaled_run.faces == reference.faces);
    CHECK(unscaled_run.decisions == reference.decisions);
    const Run rescaled_run = run(scaled, true);  // computed on the rescaled points
    CHECK(rescaled_run.faces == reference.faces);
    CHECK(rescaled_run.decisions == reference.decisions);
  }
}

TEST_CASE("The rescaling factor: 1 in the kept range, shared powers of 2 and 5 removed outside it", "[io][scale]") {
  const Point3 a{Rational(3), Rational(1, 2), Rational(0)};
  CHECK(rescaling_factor({a}) == 1);
  // 1.5e300 and 2.2e300: the factor leaves the integers 15 and 22.
  const Rational e300 = Rational(mpz_class("1" + std::string(300, '0')));
  const Point3 big{Rational(15) * e300 / 10, Rational(22) * e300 / 10, Rational(0)};
  const Rational f = rescaling_factor({big});
  CHECK(big.x * f == 15);
  CHECK(big.y * f == 22);
  // 1e-300: tiny, becomes 1.
  const Point3 tiny{Rational(mpz_class(1), e300.get_num()), Rational(0), Rational(0)};
  CHECK(tiny.x * rescaling_factor({tiny}) == 1);
  // 3^200 shares no 2 or 5: a power of two brings it near 1.
  mpz_class three;
  mpz_ui_pow_ui(three.get_mpz_t(), 3, 200);
  const Point3 odd{Rational(three), Rational(0), Rational(0)};
  const Rational g = odd.x * rescaling_factor({odd});
  CHECK(g >= Rational(1, 4));
  CHECK(g <= 4);
}

TEST_CASE("Degenerate input: on one line, in one plane", "[io]") {
  auto p = [](long x, long y, long z) { return Point3{Rational(x), Rational(y), Rational(z)}; };
  CHECK(all_on_one_line({p(0, 0, 0), p(1, 2, 3), p(2, 4, 6), p(-1, -2, -3)}));
  CHECK(all_on_one_line({p(1, 1, 1), p(1, 1, 1), p(2, 2, 2)}));
  CHECK_FALSE(all_on_one_line({p(0, 0, 0), p(1, 2, 3), p(2, 4, 7)}));
  CHECK(all_in_one_plane({p(0, 0, 0), p(1, 0, 0), p(0, 1, 0), p(5, 7, 0)}));
  CHECK_FALSE(all_in_one_plane({p(0, 0, 0), p(1, 0, 0), p(0, 1, 0), p(0, 0, 1)}));
}

}  // namespace sdg
