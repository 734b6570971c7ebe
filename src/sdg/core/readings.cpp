#include "sdg/core/readings.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace sdg {
namespace {

// The value of a reading in the three profiles: legacy, paper, closed-surface.
std::map<std::string, std::string> in_profiles(const std::string& legacy, const std::string& paper,
                                               const std::string& closed_surface) {
  return {{"legacy", legacy}, {"paper", paper}, {"closed-surface", closed_surface}};
}

}  // namespace

const std::vector<ReadingInfo>& reading_registry() {
  static const std::vector<ReadingInfo> table = {
      {"rule02_point_range", "Rule 2",
       "An edge ab to be inserted in the graph has to fulfill the following condition: There is no point p where "
       "one of the angles arc(a,b,p) and arc(b,a,p) with ab is smaller than thin_triangle_anglemin",
       {{"all_beside", "every point of P that lies beside the segment ab (both angles at a and b below 90 degrees)"},
        {"neighbours_beside",
         "the graph neighbours of a and of b that lie beside ab: the points that can form a triangle with ab"},
        {"beside_unforced",
         "every point beside ab, except one whose thin triangle is forced: it makes ab thin at one end only, shares a "
         "graph edge with the other end, and on that side every triangle on this short edge is thin"},
        {"beside_except_short_edge",
         "every point beside ab, except one that makes ab thin at one end only and shares a graph edge with the other "
         "end (whether or not a wider triangle on that short edge exists)"},
        {"beside_except_needle",
         "every point beside ab, except one that makes ab thin at one end only, shares a graph edge with the other end "
         "and lies within |ab|*sin(thin_triangle_anglemin) of it: the thin triangle is a needle on a short edge, not a "
         "cap over the middle of ab"},
        {"beside_except_forced_or_needle",
         "every point beside ab, except one that beside_unforced or beside_except_needle exempts: its thin triangle is "
         "forced on that side, or it is a needle on a short edge"}},
       in_profiles("all_beside", "beside_except_forced_or_needle", "beside_except_short_edge"), false, "docs/spec/readings.md#rule02_point_range"},
      {"rule02_in_step7", "Rule 2, Step 7",
       "IF the edge pair ee, the point p and the induced triangle fulfill ... Thin Triangle Rule 2",
       {{"closing_edge", "the closing edge ab, when new, is judged as any edge to be inserted (rule02_point_range)"},
        {"induced_triangle",
         "the induced triangle pab: refused when its angle at a or at b is below thin_triangle_anglemin"}},
       in_profiles("closing_edge", "closing_edge", "closing_edge"), false, "docs/spec/readings.md#rule02_in_step7"},
      {"step2_length_reference", "Step 2",
       "The point which is chosen has to be the nearest one in a specified search cone defined by the leaf edge and "
       "must not exceed the length of the leaf edge by a certain factor. This is to make sure that the new point lies "
       "close to the leaf point in the sense of the point density in the neighborhood of the leaf point",
       {{"leaf_edge", "|e_add| <= leaf_srch_len_factmax * |e_leaf|"},
        {"neighbour_edges",
         "|e_add| <= leaf_srch_len_factmax * the longest SDG(1) edge at the leaf's neighbour (the leaf edge included): "
         "the density near the leaf, also when the leaf edge is a close pair"}},
       in_profiles("leaf_edge", "leaf_edge", "neighbour_edges"), false, "docs/spec/readings.md#step2_length_reference"},
      {"step6_partner", "Step 6",
       "Search the nearest almost parallel edge e1 according to the Definition of Almost Parallel 4 and the Search "
       "Space Rule 7",
       {{"nearest_associated",
         "the nearest edge (midpoint distance) among those that are almost parallel and in the search space"},
        {"nearest_in_search_space",
         "the nearest edge in the search space; it must be almost parallel, else e gets no quadrilateral"}},
       in_profiles("nearest_associated", "nearest_in_search_space", "nearest_in_search_space"), false,
       "docs/spec/readings.md#step6_partner"},
      {"rule13_scope", "Rule 13",
       "holes in the surface are areas bordered by a sequence of edges enclosing angles that do not fall below a "
       "certain maximum value. Thus, if we demand a certain maximum angle for the edge pairs to perform the border "
       "detection ... The angle enclosed by a triangle-inducing pair of incident edges must not exceed a given "
       "constant bound edgepair_anglemax",
       {{"every_pair", "every triangle-inducing edge pair is bounded by edgepair_anglemax"},
        {"border_pairs",
         "the bound detects borders: it judges a pair of border edges (each already with exactly one triangle); a "
         "pair with an edge that has no triangle yet is not a border"},
        {"fan_border_pairs",
         "the bound judges a pair of consecutive border edges: the two border edges (one triangle each) of one fan at "
         "p; a pair that would join two fans at p, or with an edge that has no triangle yet, encloses no border angle"}},
       in_profiles("every_pair", "fan_border_pairs", "fan_border_pairs"), false, "docs/spec/readings.md#rule13_scope"},
      {"rule14_scope", "Rule 14",
       "A triangle which is induced by an edge pair of a point pi can be inserted if the triangulation around this "
       "point stays optimal according to Definition 5",
       {{"pair_point", "the triangulation around the edge pair's point p stays optimal"},
        {"all_corners", "the triangulations around all three corners of the triangle stay optimal"}},
       in_profiles("pair_point", "pair_point", "pair_point"), false, "docs/spec/readings.md#rule14_scope"},
      {"def5_completion", "Definition 5, Rule 14",
       "Consider the situation around a point where the triangulation is not yet closed ... The optimal "
       "triangulation is then computed by preserving the already inserted triangles and by taking the remaining "
       "edges to complete the triangulation around a point by maximizing the above mentioned sum",
       {{"every_triangle",
         "a completion may use every non-degenerate triangle p x y on two edges px, py of the graph that fits the "
         "kept triangles (at most two at an edge, no intersection)"},
        {"admitted_triangles",
         "a completion uses only the triangles p x y that Step 7's other rules (1, 2, 9-13) admit at that moment: a "
         "triangle the filling can no longer insert is no way to complete the triangulation"}},
       in_profiles("every_triangle", "admitted_triangles", "every_triangle"), false,
       "docs/spec/readings.md#def5_completion"},
      {"step7_pair_revisit", "Step 7",
       "Among all pairs of incident edges not yet inducing a triangle, one with the smallest enclosing angle is "
       "chosen ... This process is continued as long as suitable pairs of edges exist (Section 3); WHILE there is an "
       "edge pair of the Graph G which was not yet considered (Operation 4)",
       {{"once", "every edge pair is considered once (Operation 4), a Rule 14 refusal again when its point gets a face"},
        {"until_no_insertion",
         "after the queue, every refused pair whose triangle is still missing is considered again, in angle order, "
         "as long as a round inserts a face"}},
       in_profiles("once", "once", "once"), false, "docs/spec/readings.md#step7_pair_revisit"},
      {"step4_spike_objects", "Step 4, Rule 3",
       "For data sites generated by random sampling of the object(s) we invent the following rule for "
       "disconnecting areas in the graph ... Operation: Disconnect different objects in the graph from each other",
       {{"off", "every edge that Rule 3 or Rule 4 refuses is deleted, whatever it cuts off"},
        {"on",
         "an edge ab that Rule 3 refuses stays when condition 1 fails at one end a only and the part it would cut off "
         "at a lies within |ab| of a (a density spike inside Rule 3's own sphere), or when a part it would cut off has "
         "fewer than three points (no triangle, so no surface): not a different object"}},
       in_profiles("off", "on", "on"), false, "docs/spec/readings.md#step4_spike_objects"},
      {"close_holes", "after Step 7 (extension)",
       "the user should be able to apply some kind of re-engineering of the reconstructed object(s) ... The types of "
       "interaction can be generating new rules (and parameters)",
       {{"off", "the mesh is Step 7's"},
        {"on",
         "every boundary loop is filled again by Step 7's edge-pair procedure on its points with Rule 13 lifted (then "
         "Rules 13 and 2, then 13, 2 and 12, then 13, 2, 12 and 11) and Rule 3 on the new edges; the fill is kept only when it closes the "
         "loop"}},
       in_profiles("off", "off", "on"), true, "docs/spec/readings.md#close_holes"},
  };
  return table;
}

const ReadingInfo* find_reading(const std::string& name) {
  for (const ReadingInfo& r : reading_registry())
    if (r.name == name) return &r;
  return nullptr;
}

const std::vector<std::string>& reading_profiles() {
  static const std::vector<std::string> names = {"paper", "legacy", "closed-surface"};
  return names;
}

const std::string& default_profile() { return reading_profiles().front(); }

ReadingSet::ReadingSet() : ReadingSet(profile(default_profile())) {}

ReadingSet ReadingSet::profile(const std::string& name) {
  const auto& names = reading_profiles();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw std::invalid_argument("unknown reading profile '" + name + "' (paper, legacy or closed-surface)");
  ReadingSet set{Unset{}};
  set.profile_ = name;
  for (const ReadingInfo& r : reading_registry()) set.values_[r.name] = r.profile_values.at(name);
  return set;
}

void ReadingSet::set(const std::string& name, const std::string& value) {
  const ReadingInfo* r = find_reading(name);
  if (!r) throw std::invalid_argument("unknown reading '" + name + "' (see `sdg readings`)");
  std::string known;
  for (const ReadingAlternative& a : r->alternatives) {
    if (a.value == value) {
      values_[name] = value;
      return;
    }
    known += (known.empty() ? "" : ", ") + a.value;
  }
  throw std::invalid_argument("reading " + name + " has no alternative '" + value + "' (" + known + ")");
}

void ReadingSet::set_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--reading expects NAME=VALUE, got '" + assignment + "'");
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

const std::string& ReadingSet::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::invalid_argument("unknown reading '" + name + "'");
  return it->second;
}

std::vector<std::pair<std::string, std::string>> ReadingSet::changes() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const ReadingInfo& r : reading_registry())
    if (values_.at(r.name) != r.profile_values.at(profile_)) out.emplace_back(r.name, values_.at(r.name));
  return out;
}

std::vector<std::pair<std::string, std::string>> ReadingSet::values() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const ReadingInfo& r : reading_registry()) out.emplace_back(r.name, values_.at(r.name));
  return out;
}

std::string ReadingSet::summary() const {
  std::string s = profile_;
  const auto changed = changes();
  for (std::size_t k = 0; k < changed.size(); ++k)
    s += (k == 0 ? " with " : ", ") + changed[k].first + "=" + changed[k].second;
  return s;
}

std::string readings_table(const ReadingSet& current) {
  std::ostringstream out;
  for (const ReadingInfo& r : reading_registry()) {
    out << r.name << "  (" << r.paper << (r.extension ? ", beyond the paper" : "") << ")  = "
        << current.value(r.name) << "\n    \"" << r.words << "\"\n";
    for (const ReadingAlternative& a : r.alternatives) {
      out << "    " << a.value << ": " << a.description << "  [";
      std::string in;
      for (const std::string& p : reading_profiles())
        if (r.profile_values.at(p) == a.value) in += (in.empty() ? "" : ", ") + p;
      out << (in.empty() ? "no profile" : in) << "]\n";
    }
    out << "    " << r.spec << "\n";
  }
  out << "\nProfiles: paper (the default), legacy (sdg's readings before they were first-class; older bundles), "
         "closed-surface (paper with the extensions beyond the paper).\n";
  return out.str();
}

}  // namespace sdg
