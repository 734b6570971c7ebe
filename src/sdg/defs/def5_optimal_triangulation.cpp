#include "sdg/defs/def5_optimal_triangulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <tuple>

namespace sdg {

TriangulationAroundPoint::TriangulationAroundPoint(const EnclosedPoints& points, std::size_t p,
                                                   std::vector<std::size_t> neighbours,
                                                   const TriangleIntersection& test)
    : points_(points), p_(p), neighbours_(std::move(neighbours)), test_(test) {
  if (points.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("Definition 5: more than 2^32 - 1 points");  // the memos' keys
  set_kept({});
}

int TriangulationAroundPoint::local(std::size_t x) const {
  const auto it = std::lower_bound(neighbours_.begin(), neighbours_.end(), x);
  return it != neighbours_.end() && *it == x ? int(it - neighbours_.begin()) : -1;
}

void TriangulationAroundPoint::set_neighbours(std::vector<std::size_t> neighbours) {
  neighbours_ = std::move(neighbours);
  set_kept({});
}

bool TriangulationAroundPoint::compatible(int pos1, int pos2) const {
  const auto& a = admissible_[std::size_t(pos1)];
  const auto& b = admissible_[std::size_t(pos2)];
  EdgeKey e1{neighbours_[std::size_t(a.first)], neighbours_[std::size_t(a.second)]};
  EdgeKey e2{neighbours_[std::size_t(b.first)], neighbours_[std::size_t(b.second)]};
  if (e2 < e1) std::swap(e1, e2);
  const std::array<std::uint32_t, 4> key{std::uint32_t(e1.first), std::uint32_t(e1.second), std::uint32_t(e2.first),
                                         std::uint32_t(e2.second)};
  const auto it = compatible_memo_.find(key);
  if (it != compatible_memo_.end()) return it->second;
  const bool ok = !test_.intersect(canonical_face(p_, e1.first, e1.second), canonical_face(p_, e2.first, e2.second));
  compatible_memo_.emplace(key, ok);
  return ok;
}

const ExactAngle& TriangulationAroundPoint::weight(int v, int a, int b) const {
  if (a > b) std::swap(a, b);
  const std::array<std::uint32_t, 3> key{std::uint32_t(neighbours_[std::size_t(v)]),
                                         std::uint32_t(neighbours_[std::size_t(a)]),
                                         std::uint32_t(neighbours_[std::size_t(b)])};
  auto it = weights_.find(key);
  if (it == weights_.end())
    it = weights_.emplace(std::piecewise_construct, std::forward_as_tuple(key),
                          std::forward_as_tuple(points_, p_, key[0], key[1], key[2]))
             .first;
  return it->second;
}

void TriangulationAroundPoint::set_excluded(std::vector<EdgeKey> excluded) {
  std::sort(excluded.begin(), excluded.end());
  if (excluded == excluded_) return;
  excluded_ = std::move(excluded);
  select_admissible();
}

void TriangulationAroundPoint::select_admissible() {
  optimum_known_ = false;
  admissible_.clear();
  for (const auto& [i, j] : fitting_)
    if (!std::binary_search(excluded_.begin(), excluded_.end(),
                            EdgeKey{neighbours_[std::size_t(i)], neighbours_[std::size_t(j)]}))
      admissible_.push_back({i, j});
  admissible_at_.assign(neighbours_.size(), {});
  for (int q = 0; q < int(admissible_.size()); ++q) {
    admissible_at_[std::size_t(admissible_[std::size_t(q)].first)].push_back(q);
    admissible_at_[std::size_t(admissible_[std::size_t(q)].second)].push_back(q);
  }
}

void TriangulationAroundPoint::set_kept(const std::vector<EdgeKey>& kept) {
  const std::size_t d = neighbours_.size();
  kept_.clear();
  std::vector<int> degree(d, 0);
  for (const auto& [x, y] : kept) {
    int i = local(x), j = local(y);
    if (i > j) std::swap(i, j);
    kept_.push_back({i, j});
    ++degree[std::size_t(i)], ++degree[std::size_t(j)];
  }
  std::sort(kept_.begin(), kept_.end());
  fitting_.clear();
  for (int i = 0; i < int(d); ++i)
    for (int j = i + 1; j < int(d); ++j) {
      if (degree[std::size_t(i)] >= 2 || degree[std::size_t(j)] >= 2) continue;
      if (std::binary_search(kept_.begin(), kept_.end(), std::pair<int, int>{i, j})) continue;
      if (collinear(points_, p_, neighbours_[std::size_t(i)], neighbours_[std::size_t(j)])) continue;
      const Face f = canonical_face(p_, neighbours_[std::size_t(i)], neighbours_[std::size_t(j)]);
      bool ok = true;
      for (const auto& [a, b] : kept_)
        if (test_.intersect(f, canonical_face(p_, neighbours_[std::size_t(a)], neighbours_[std::size_t(b)]))) {
          ok = false;
          break;
        }
      if (ok) fitting_.push_back({i, j});
    }
  select_admissible();
}

// One depth-first search over the admissible triangles (see the header).
struct Def5Search {
  enum Mode { kMaximize, kReach, kExhaustive, kCollect };

  struct State {
    std::vector<int> degree;
    std::vector<std::array<int, 2>> partner;
    std::vector<int> blocked;  // per admissible position: chosen triangles it intersects
    std::vector<const ExactAngle*> angles;
    std::vector<int> chosen;  // included admissible positions
    AngleSumBounds value;
    bool has_marked = false;
  };

  Def5Search(const TriangulationAroundPoint& f, Mode m, int forced_position = -1)
      : fan(f), mode(m), forced(forced_position) {}

  const TriangulationAroundPoint& fan;
  Mode mode;
  int forced = -1;                       // admissible position included from the start
  int marked = -1;                       // kExhaustive: the position whose completions are tracked
  std::vector<const ExactAngle*> best;   // kMaximize / kExhaustive: best so far; kReach: the target
  AngleSumBounds best_value;
  bool have_best = false;
  std::vector<const ExactAngle*> best_forced;  // kExhaustive: best containing `marked`
  bool have_best_forced = false;
  bool found = false;                    // kReach: a completion reaches the target
  std::vector<bool> in_optimum;          // kCollect: positions in a completion equal to `best`
  std::vector<int> best_chosen;          // kMaximize: the triangles of `best`
  std::vector<int> found_chosen;         // kReach: the triangles of the completion that reached it
  std::size_t nodes = 0;

  State initial() const {
    const std::size_t d = fan.neighbours_.size();
    State s;
    s.degree.assign(d, 0);
    s.partner.assign(d, {-1, -1});
    s.blocked.assign(fan.admissible_.size(), 0);
    for (const auto& [i, j] : fan.kept_) add_link(s, i, j);
    return s;
  }

  void add_link(State& s, int i, int j) const {
    for (const auto& [v, o] : {std::pair<int, int>{i, j}, std::pair<int, int>{j, i}}) {
      s.partner[std::size_t(v)][std::size_t(s.degree[std::size_t(v)])] = o;
      if (++s.degree[std::size_t(v)] == 2) {
        const ExactAngle& w = fan.weight(v, s.partner[std::size_t(v)][0], s.partner[std::size_t(v)][1]);
        s.angles.push_back(&w);
        s.value.add(w);
      }
    }
  }

  bool includable(const State& s, int q) const {
    const auto& [i, j] = fan.admissible_[std::size_t(q)];
    return s.blocked[std::size_t(q)] == 0 && s.degree[std::size_t(i)] < 2 && s.degree[std::size_t(j)] < 2;
  }

  void include(State& s, int q) const {
    const auto& [i, j] = fan.admissible_[std::size_t(q)];
    add_link(s, i, j);
    s.chosen.push_back(q);
    for (int r = 0; r < int(fan.admissible_.size()); ++r)
      if (r != q && !fan.compatible(q, r)) ++s.blocked[std::size_t(r)];
  }

  // A certified upper bound of the value of every completion of s that decides
  // positions >= k (and never re-decides `forced`).
  double upper_bound(const State& s, int k) const {
    AngleSumBounds bound = s.value;
    const double pi_up = std::nextafter(M_PI, 4.0);  // M_PI as a double is below π
    for (std::size_t v = 0; v < s.degree.size(); ++v) {
      if (s.degree[v] == 2) continue;
      double gain = 0;
      int open = 0;
      for (int q : fan.admissible_at_[v]) {
        if (q < k || q == forced || !includable(s, q)) continue;
        ++open;
        if (s.degree[v] == 1) {
          const auto& [i, j] = fan.admissible_[std::size_t(q)];
          gain = std::max(gain, fan.weight(int(v), s.partner[v][0], int(v) == i ? j : i).hi);
        }
      }
      if (s.degree[v] == 1) bound.add(gain, gain);
      else if (open >= 2) bound.add(pi_up, pi_up);
    }
    return bound.hi();
  }

  // Strictly better than `best` (exactly).
  bool beats(const State& s, const std::vector<const ExactAngle*>& other, const AngleSumBounds& other_value) const {
    if (s.value.lo() > other_value.hi()) return true;
    if (s.value.hi() < other_value.lo()) return false;
    return compare_angle_sums(s.angles, other) == CGAL::LARGER;
  }

  void leaf(const State& s) {
    if (mode == kCollect) {
      if (s.value.hi() >= best_value.lo() && compare_angle_sums(s.angles, best) == CGAL::EQUAL)
        for (int q : s.chosen) in_optimum[std::size_t(q)] = true;
      return;
    }
    if (mode == kReach) {
      found = s.value.hi() >= best_value.lo() && compare_angle_sums(s.angles, best) != CGAL::SMALLER;
      if (found) found_chosen = s.chosen;
      return;
    }
    if (!have_best || beats(s, best, best_value))
      best = s.angles, best_value = s.value, best_chosen = s.chosen, have_best = true;
    if (mode == kExhaustive && s.has_marked &&
        (!have_best_forced || compare_angle_sums(s.angles, best_forced) == CGAL::LARGER))
      best_forced = s.angles, have_best_forced = true;
  }

  void run(const State& s, int k) {
    ++nodes;
    if (found) return;
    if ((mode == kMaximize || mode == kReach) && have_best) {
      const double bound = upper_bound(s, k);
      if (mode == kReach ? bound < best_value.lo() : bound <= best_value.lo()) return;
    }
    if (k == int(fan.admissible_.size())) return leaf(s);
    if (k != forced && includable(s, k)) {
      State t = s;
      include(t, k);
      t.has_marked = t.has_marked || k == marked;
      run(t, k + 1);
      if (found) return;
    }
    run(s, k + 1);
  }
};

namespace {

int position(const std::vector<std::pair<int, int>>& admissible, int i, int j) {
  if (i > j) std::swap(i, j);
  const auto it = std::lower_bound(admissible.begin(), admissible.end(), std::pair<int, int>{i, j});
  return it != admissible.end() && *it == std::pair<int, int>{i, j} ? int(it - admissible.begin()) : -1;
}

}  // namespace

void TriangulationAroundPoint::ensure_optimum() const {
  if (optimum_known_) return;
  Def5Search search{*this, Def5Search::kMaximize};
  search.run(search.initial(), 0);
  nodes_ += search.nodes;
  optimum_ = search.best;
  optimum_chosen_ = search.best_chosen;
  optimum_lo_ = search.best_value.lo();
  optimum_hi_ = search.best_value.hi();
  optimum_known_ = true;
}

bool TriangulationAroundPoint::in_optimal_triangulation(std::size_t x, std::size_t y) const {
  nodes_ = 0;
  return reaching_completion(x, y).has_value();
}

std::optional<std::vector<int>> TriangulationAroundPoint::reaching_completion(std::size_t x, std::size_t y) const {
  const int q = position(admissible_, local(x), local(y));
  if (local(x) < 0 || local(y) < 0 || q < 0) return std::nullopt;
  ensure_optimum();
  // Some completion containing p x y reaches the optimum.
  Def5Search reach{*this, Def5Search::kReach, q};
  reach.best = optimum_, reach.best_value = AngleSumBounds(optimum_lo_, optimum_hi_), reach.have_best = true;
  Def5Search::State s = reach.initial();
  reach.include(s, q);
  reach.run(s, 0);
  nodes_ += reach.nodes;
  if (!reach.found) return std::nullopt;
  return reach.found_chosen;
}

// Exact and lazy: only the triangles of the completions found are asked. An
// optimum made of admitted triangles is the optimum over the admitted ones
// (leaving out more triangles cannot raise it), and a completion of admitted
// triangles with p x y that reaches it answers yes; when none reaches it
// among the triangles not left out, none does among the admitted ones.
bool TriangulationAroundPoint::in_optimal_admitted_triangulation(std::size_t x, std::size_t y,
                                                                 const TriangleAdmits& admits) {
  nodes_ = 0;
  std::vector<EdgeKey> still;  // an earlier question's refusals, asked again: the state may have changed
  for (const EdgeKey& e : excluded_)
    if (!admits(e.first, e.second)) still.push_back(e);
  set_excluded(still);
  std::set<EdgeKey> asked(excluded_.begin(), excluded_.end());
  asked.insert(edge_key(x, y));  // the candidate: it has just passed the rules
  auto first_refused = [&](const std::vector<int>& chosen) -> std::optional<EdgeKey> {
    for (int q : chosen) {
      const auto& [i, j] = admissible_[std::size_t(q)];
      const EdgeKey e{neighbours_[std::size_t(i)], neighbours_[std::size_t(j)]};
      if (asked.insert(e).second && !admits(e.first, e.second)) return e;
    }
    return std::nullopt;
  };
  auto leave_out = [&](const EdgeKey& e) {
    std::vector<EdgeKey> more = excluded_;
    more.push_back(e);
    set_excluded(std::move(more));
  };
  for (;;) {
    ensure_optimum();
    if (const auto e = first_refused(optimum_chosen_)) {
      leave_out(*e);
      continue;
    }
    const std::optional<std::vector<int>> reached = reaching_completion(x, y);
    if (!reached) return false;
    if (const auto e = first_refused(*reached)) {
      leave_out(*e);
      continue;
    }
    return true;
  }
}

bool TriangulationAroundPoint::in_optimal_admitted_triangulation_exhaustive(std::size_t x, std::size_t y,
                                                                            const TriangleAdmits& admits) {
  set_excluded({});
  std::vector<EdgeKey> refused;
  for (const auto& [i, j] : admissible_) {
    const EdgeKey e{neighbours_[std::size_t(i)], neighbours_[std::size_t(j)]};
    if (e != edge_key(x, y) && !admits(e.first, e.second)) refused.push_back(e);
  }
  set_excluded(std::move(refused));
  return in_optimal_triangulation_exhaustive(x, y);
}

bool TriangulationAroundPoint::in_optimal_triangulation_exhaustive(std::size_t x, std::size_t y) const {
  nodes_ = 0;
  const int q = position(admissible_, local(x), local(y));
  if (local(x) < 0 || local(y) < 0 || q < 0) return false;
  Def5Search all{*this, Def5Search::kExhaustive};
  all.marked = q;
  all.run(all.initial(), 0);
  nodes_ = all.nodes;
  return all.have_best_forced && compare_angle_sums(all.best_forced, all.best) == CGAL::EQUAL;
}

std::vector<EdgeKey> TriangulationAroundPoint::optimal_triangles() const {
  std::vector<EdgeKey> out;
  std::size_t nodes = 0;
  for (const auto& [i, j] : admissible_) {
    const std::size_t x = neighbours_[std::size_t(i)], y = neighbours_[std::size_t(j)];
    if (in_optimal_triangulation(x, y)) out.push_back(edge_key(x, y));
    nodes += nodes_;
  }
  nodes_ = nodes;
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<EdgeKey> TriangulationAroundPoint::optimal_triangles_exhaustive() const {
  Def5Search all{*this, Def5Search::kExhaustive};
  all.run(all.initial(), 0);
  Def5Search collect{*this, Def5Search::kCollect};
  collect.best = all.best, collect.best_value = all.best_value, collect.have_best = true;
  collect.in_optimum.assign(admissible_.size(), false);
  collect.run(collect.initial(), 0);
  nodes_ = all.nodes + collect.nodes;
  std::vector<EdgeKey> out;
  for (std::size_t q = 0; q < admissible_.size(); ++q)
    if (collect.in_optimum[q])
      out.push_back(edge_key(neighbours_[std::size_t(admissible_[q].first)], neighbours_[std::size_t(admissible_[q].second)]));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<const ExactAngle*> TriangulationAroundPoint::optimum() const {
  nodes_ = 0;
  ensure_optimum();
  return optimum_;
}

std::vector<const ExactAngle*> TriangulationAroundPoint::optimum_exhaustive() const {
  Def5Search search{*this, Def5Search::kExhaustive};
  search.run(search.initial(), 0);
  nodes_ = search.nodes;
  return search.best;
}

}  // namespace sdg
