#include "sdg/core/readings.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <stdexcept>

using namespace sdg;

TEST_CASE("readings: every profile gives every reading one of its alternatives") {
  REQUIRE_FALSE(reading_registry().empty());
  std::set<std::string> names;
  for (const ReadingInfo& r : reading_registry()) {
    CHECK(names.insert(r.name).second);
    CHECK_FALSE(r.words.empty());
    CHECK(r.spec.rfind("docs/spec/readings.md#" + r.name, 0) == 0);
    REQUIRE(r.alternatives.size() >= 2);
    for (const std::string& profile : reading_profiles()) {
      REQUIRE(r.profile_values.count(profile) == 1);
      bool known = false;
      for (const ReadingAlternative& a : r.alternatives) known |= a.value == r.profile_values.at(profile);
      CHECK(known);
    }
  }
}

TEST_CASE("readings: extensions are off in the paper and legacy profiles, on in closed-surface") {
  for (const ReadingInfo& r : reading_registry()) {
    if (!r.extension) continue;
    CHECK(r.profile_values.at("paper") == "off");
    CHECK(r.profile_values.at("legacy") == "off");
    CHECK(r.profile_values.at("closed-surface") == "on");
  }
}

TEST_CASE("readings: the default set is the paper profile without changes") {
  const ReadingSet defaults;
  CHECK(defaults.profile_name() == "paper");
  CHECK(default_profile() == "paper");
  CHECK(defaults.changes().empty());
  CHECK(defaults.summary() == "paper");
  CHECK_FALSE(defaults.is_legacy());
  CHECK(ReadingSet::profile("legacy").is_legacy());
}

TEST_CASE("readings: a changed reading is reported against its profile") {
  ReadingSet r = ReadingSet::profile("legacy");
  r.set_assignment("rule14_scope=all_corners");
  CHECK(r.value("rule14_scope") == "all_corners");
  CHECK(r.is("rule14_scope", "all_corners"));
  CHECK_FALSE(r.is_legacy());
  REQUIRE(r.changes().size() == 1);
  CHECK(r.summary() == "legacy with rule14_scope=all_corners");
  r.set("rule14_scope", "pair_point");
  CHECK(r.is_legacy());
  CHECK(r == ReadingSet::profile("legacy"));
}

TEST_CASE("readings: unknown profiles, readings and values are errors that name the choices") {
  CHECK_THROWS_AS(ReadingSet::profile("fast"), std::invalid_argument);
  ReadingSet r;
  CHECK_THROWS_WITH(r.set("rule99", "x"), Catch::Contains("unknown reading"));
  CHECK_THROWS_WITH(r.set("rule14_scope", "everywhere"), Catch::Contains("pair_point, all_corners"));
  CHECK_THROWS_AS(r.set_assignment("rule14_scope"), std::invalid_argument);
  CHECK_THROWS_AS(r.set_assignment("=x"), std::invalid_argument);
  CHECK_THROWS_AS(r.value("nothing"), std::invalid_argument);
}

TEST_CASE("readings: the table names every reading, its alternatives and the profiles choosing them") {
  const std::string table = readings_table(ReadingSet());
  for (const ReadingInfo& r : reading_registry()) {
    CHECK(table.find(r.name) != std::string::npos);
    for (const ReadingAlternative& a : r.alternatives) CHECK(table.find(a.value + ": ") != std::string::npos);
  }
  CHECK(table.find("beyond the paper") != std::string::npos);
}
