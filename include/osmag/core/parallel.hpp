// Independent jobs on several threads (per-area precomputation, batches): each index runs
// once, on whichever thread is free next, so that uneven jobs (a corridor with 300 doors
// beside rooms with one) keep every thread busy. Results go where the body puts them, by
// index, so they do not depend on the number of threads.
#pragma once

#include <cstddef>
#include <functional>

namespace osmag {

/// Threads for a request: `requested`, or every core for 0 (at least 1).
unsigned thread_count(unsigned requested) noexcept;

/// Runs body(i) for every i in [0, count) on up to `threads` threads (0: every core; the
/// caller's one among them) and returns when all have run. body must be safe to call concurrently
/// for different indices. The first exception a body throws is rethrown here once every
/// thread has stopped; indices not yet started are then skipped.
void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& body);

}  // namespace osmag
