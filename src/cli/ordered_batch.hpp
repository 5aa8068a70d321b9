// Batches of independent jobs on several threads whose outputs are written in input order
// as they complete (plan --queries, table): a block of jobs at a time, so that output
// streams and memory stays bounded.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace osmag::cli {

/// Runs work(i) for i in [0, count) on `threads` threads (0: every core), `block` jobs at
/// a time; after each block, emit() gets the block's outputs in input order (not joined
/// into one string: a block's text is megabytes). work must be safe to call concurrently;
/// emit runs on the calling thread. An exception thrown by a job is rethrown here after
/// the block's threads have ended.
void run_ordered(std::size_t count, unsigned threads, const std::function<std::string(std::size_t)>& work,
                 const std::function<void(const std::vector<std::string>&)>& emit, std::size_t block = 4096);

}  // namespace osmag::cli
