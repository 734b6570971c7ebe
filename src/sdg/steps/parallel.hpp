// Deterministic parallel evaluation (docs/performance.md, "Threads").
//
// for_each_index(threads, n, f) calls f(i) once for every i in [0, n): in
// order on the calling thread when threads <= 1, else on a TBB arena of
// `threads` workers in any order. f must write only to its own slot i (and read
// shared data that nothing writes meanwhile); the caller then merges the slots
// in index order, so the result never depends on the thread count or on
// scheduling.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstddef>

namespace sdg {

template <class F>
void for_each_index(unsigned threads, std::size_t n, const F& f) {
  if (threads <= 1 || n < 2) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  tbb::task_arena arena(static_cast<int>(threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
  });
}

}  // namespace sdg
