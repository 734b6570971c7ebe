// The kinds of point sets of the paper's examples (docs/gallery.md):
// each shape in an evenly spaced form (no seed; the count is approximate) and a
// random form (n points, seeded). Truth of each shape: tools/examples/examples.tsv.
#pragma once

#include "sampler.hpp"

#include <functional>
#include <string>
#include <vector>

namespace sdg_examples {

// Names accepted by paper_shape(): "cube", "plane-hole", "linked-tori", "cup",
// "spiral-tube", "head", "mask"; with the prefix "even-" the evenly spaced form.
const std::vector<std::string>& paper_shape_names();
bool is_paper_shape(const std::string& name);
std::vector<P> paper_shape(const std::string& name, std::size_t n, std::uint64_t seed);
// The random form's point generator of a paper shape (name without "even-").
std::function<P(Sampler&)> paper_random_shape(const std::string& name);
// The relative local spacing of the random form at p (1: uniform density; the
// head's grows from 1 at the face to sqrt(10) at the back), and its maximum.
double paper_shape_spacing(const std::string& name, const P& p);
double paper_shape_max_spacing(const std::string& name);

}  // namespace sdg_examples
