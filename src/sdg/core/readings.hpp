// Readings: the named interpretations of the paper's sentences that can be
// read in more than one way (docs/spec/readings.md). Each reading has a name,
// the paper's words, its alternatives, and the value each named profile gives
// it; a run's ReadingSet holds one value per reading. Rules and steps resolve
// the values they depend on once, when they are constructed.
//
// Profiles (named reading sets):
//   paper           the defaults: for every reading the alternative chosen by
//                   the evidence of docs/spec/readings.md; no extension
//   legacy          the readings of sdg before readings were first-class; it
//                   reproduces every older bundle and trace byte for byte
//   closed-surface  paper, with the extensions beyond the paper switched on
//
//   sdg::ReadingSet r = sdg::ReadingSet::profile("paper");
//   r.set("rule14_scope", "all_corners");   // throws std::invalid_argument on a bad name or value
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sdg {

struct ReadingAlternative {
  std::string value;        // "all_beside"
  std::string description;  // one line
};

struct ReadingInfo {
  std::string name;         // "rule02_point_range"
  std::string paper;        // where: "Rule 2", "Step 6", "Definition 5"
  std::string words;        // the paper's words the reading interprets
  std::vector<ReadingAlternative> alternatives;
  std::map<std::string, std::string> profile_values;  // profile name -> value
  bool extension = false;   // beyond the paper: off in `paper` and `legacy`
  std::string spec;         // the docs/spec section
};

// Every reading, in the order of the paper.
const std::vector<ReadingInfo>& reading_registry();
const ReadingInfo* find_reading(const std::string& name);

// "paper", "legacy", "closed-surface".
const std::vector<std::string>& reading_profiles();
const std::string& default_profile();  // "paper"

class ReadingSet {
 public:
  // The default profile.
  ReadingSet();
  // Throws std::invalid_argument for an unknown profile.
  static ReadingSet profile(const std::string& name);

  // Throws std::invalid_argument for an unknown reading or value.
  void set(const std::string& name, const std::string& value);
  // "name=value".
  void set_assignment(const std::string& assignment);

  const std::string& value(const std::string& name) const;
  bool is(const std::string& name, const std::string& value) const { return this->value(name) == value; }

  const std::string& profile_name() const { return profile_; }
  // The readings whose value differs from the profile's, in registry order.
  std::vector<std::pair<std::string, std::string>> changes() const;
  // Every reading with its value, in registry order.
  std::vector<std::pair<std::string, std::string>> values() const;
  // The legacy profile without changes: traces keep their first format.
  bool is_legacy() const { return profile_ == "legacy" && changes().empty(); }
  // One line: "paper", or "paper with rule14_scope=all_corners".
  std::string summary() const;

  bool operator==(const ReadingSet& other) const { return values_ == other.values_; }

 private:
  struct Unset {};
  explicit ReadingSet(Unset) {}
  std::string profile_;
  std::map<std::string, std::string> values_;
};

// The table printed by `sdg readings`.
std::string readings_table(const ReadingSet& current);

}  // namespace sdg
