// Random samples with a minimum spacing ("Poisson disk", dart throwing): the
// candidates come from a shape's random sampler, a candidate is kept when no
// kept point lies closer than r0 times the mean of the two points' relative
// spacings. r0 makes the expected count n reachable (86 % of saturation).
// Unlike a uniform sample (sampler.hpp), such a sample has no pair of points
// much closer than the local spacing, so it admits a mesh without thin
// triangles (docs/gallery.md: why uniform samples cannot be certified).
#pragma once

#include "sampler.hpp"

#include <functional>
#include <vector>

namespace sdg_examples {

// spacing(p) > 0: relative local spacing of the shape at p (1 for a uniform
// density); max_spacing bounds it. Stops at n points or after 200 n candidates.
std::vector<P> poisson_disk(const std::function<P(Sampler&)>& candidate, std::size_t n, std::uint64_t seed,
                            const std::function<double(const P&)>& spacing, double max_spacing);

}  // namespace sdg_examples
