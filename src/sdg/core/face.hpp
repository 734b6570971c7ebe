// A triangle as three point indices: canonical indices inside the pipeline
// (Step 7's set FT keeps them sorted, canonical_face), input indices in the
// mesh of sdg::Result and in the files the writers produce.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

namespace sdg {

using Face = std::array<std::size_t, 3>;

// The sorted triple of a, b, c: the one key of the triangle abc.
inline Face canonical_face(std::size_t a, std::size_t b, std::size_t c) {
  Face f{a, b, c};
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace sdg
