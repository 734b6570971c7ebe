#include "sdg/io/point_set.hpp"

#include "sdg/io/input_error.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

namespace sdg {

PointSet make_point_set(std::vector<Point3> input, const std::string& source, std::size_t minimum_distinct) {
  for (Point3& p : input) {  // callers of the library may hand in non-canonical fractions
    p.x.canonicalize();
    p.y.canonicalize();
    p.z.canonicalize();
  }
  std::vector<std::size_t> order(input.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Stable, so that among equal points the first input occurrence comes first.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return lexicographically_less(input[a], input[b]);
  });
  PointSet set;
  set.canonical_of_input.resize(input.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    if (!set.points.empty() && set.points.back() == input[i]) {
      ++set.duplicates_merged;
    } else {
      set.points.push_back(std::move(input[i]));  // input[i] is not read again
      set.input_index.push_back(i);
    }
    set.canonical_of_input[i] = set.points.size() - 1;
  }
  if (set.points.size() < minimum_distinct)
    throw InputError(source + ": " + std::to_string(set.points.size()) + " distinct point(s); at least " +
                     std::to_string(minimum_distinct) + " are needed");
  return set;
}

}  // namespace sdg
