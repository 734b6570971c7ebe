// sorted_vecS: an adjacency_list out-edge list selector for a sorted vector
// of unique out-edges (boost::container::flat_set, std::set's interface),
// through Boost.Graph's documented container_gen customisation. Out-edges are
// kept in target order, as with setS, without a tree node per edge.
//
// Boost.Graph finds a container's category by a qualified call
// (graph_detail::container_category), so the overloads are declared in that
// namespace before boost/pending/container_traits.hpp: include this header
// before any Boost.Graph header.
#pragma once

#include <boost/container/flat_set.hpp>

namespace sdg {
template <class T>
struct SortedVector;
struct sorted_vector_tag;
}  // namespace sdg

namespace boost {
namespace graph_detail {
struct unstable_tag;
template <class T>
sdg::sorted_vector_tag container_category(const sdg::SortedVector<T>&);
template <class T>
unstable_tag iterator_stability(const sdg::SortedVector<T>&);
}  // namespace graph_detail
}  // namespace boost

#include <boost/graph/adjacency_list.hpp>

namespace sdg {

struct sorted_vecS {};

template <class T>
struct SortedVector : boost::container::flat_set<T> {
  using boost::container::flat_set<T>::flat_set;
};

// An ordered container of unique keys whose iterators insertion invalidates.
struct sorted_vector_tag : virtual boost::graph_detail::sorted_associative_container_tag,
                           virtual boost::graph_detail::simple_associative_container_tag,
                           virtual boost::graph_detail::unique_associative_container_tag {};

}  // namespace sdg

namespace boost {
namespace graph_detail {
template <class T>
sdg::sorted_vector_tag container_category(const sdg::SortedVector<T>&) {
  return {};
}
template <class T>
unstable_tag iterator_stability(const sdg::SortedVector<T>&) {
  return {};
}
}  // namespace graph_detail

template <class ValueType>
struct container_gen<sdg::sorted_vecS, ValueType> {
  using type = sdg::SortedVector<ValueType>;
};
template <>
struct parallel_edge_traits<sdg::sorted_vecS> {
  using type = disallow_parallel_edge_tag;
};
}  // namespace boost
