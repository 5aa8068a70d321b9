#include "ordered_batch.hpp"

#include <algorithm>
#include <vector>

#include "osmag/core/parallel.hpp"

namespace osmag::cli {

void run_ordered(std::size_t count, unsigned threads, const std::function<std::string(std::size_t)>& work,
                 const std::function<void(const std::vector<std::string>&)>& emit, std::size_t block) {
    std::vector<std::string> outputs;
    for (std::size_t first = 0; first < count; first += block) {
        const std::size_t n = std::min(block, count - first);
        outputs.assign(n, std::string());
        parallel_for(n, threads, [&](std::size_t k) { outputs[k] = work(first + k); });
        emit(outputs);
    }
}

}  // namespace osmag::cli
