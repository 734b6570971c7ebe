#include "sdg/graph/sdg.hpp"

#include <algorithm>
#include <stdexcept>

namespace sdg {

bool Sdg::add_edge(std::size_t a, std::size_t b, int step) {
  if (a == b) throw std::invalid_argument("Sdg::add_edge: loop at vertex " + std::to_string(a));
  const auto [e, inserted] = boost::add_edge(a, b, *graph_);
  if (inserted) (*graph_)[e] = EdgeInfo{step, kNoFeature, next_id_++};
  return inserted;
}

bool Sdg::has_edge(std::size_t a, std::size_t b) const { return boost::edge(a, b, *graph_).second; }

void Sdg::remove_edge(std::size_t a, std::size_t b) { boost::remove_edge(a, b, *graph_); }

std::vector<std::size_t> Sdg::neighbours(std::size_t v) const {
  std::vector<std::size_t> out;
  for (auto [it, end] = boost::adjacent_vertices(v, *graph_); it != end; ++it) out.push_back(*it);
  return out;  // the out-edge lists are sorted
}

std::vector<EdgeKey> Sdg::edges() const {
  std::vector<EdgeKey> out;
  out.reserve(edge_count());
  for (auto [it, end] = boost::edges(*graph_); it != end; ++it)
    out.push_back(edge_key(boost::source(*it, *graph_), boost::target(*it, *graph_)));
  std::sort(out.begin(), out.end());
  return out;
}

const EdgeInfo& Sdg::info(std::size_t a, std::size_t b) const {
  const auto [e, found] = boost::edge(a, b, *graph_);
  if (!found) throw std::out_of_range("Sdg::info: no edge");
  return (*graph_)[e];
}

EdgeInfo& Sdg::info(std::size_t a, std::size_t b) {
  const auto [e, found] = boost::edge(a, b, *graph_);
  if (!found) throw std::out_of_range("Sdg::info: no edge");
  return (*graph_)[e];
}

}  // namespace sdg
