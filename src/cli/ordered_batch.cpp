#include "ordered_batch.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace osmag::cli {

unsigned thread_count(unsigned requested) {
    if (requested > 0) return requested;
    return std::max(1u, std::thread::hardware_concurrency());
}

void run_ordered(std::size_t count, unsigned threads, const std::function<std::string(std::size_t)>& work,
                 const std::function<void(const std::string&)>& emit, std::size_t block) {
    threads = std::max(1u, threads);
    std::vector<std::string> outputs;
    for (std::size_t first = 0; first < count; first += block) {
        const std::size_t n = std::min(block, count - first);
        outputs.assign(n, std::string());
        std::exception_ptr failure;
        std::mutex failure_mutex;
        const auto worker = [&](std::size_t offset) {
            try {
                for (std::size_t k = offset; k < n; k += threads) outputs[k] = work(first + k);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failure_mutex);
                if (!failure) failure = std::current_exception();
            }
        };
        std::vector<std::thread> pool;
        const std::size_t used = std::min<std::size_t>(threads, n);
        for (std::size_t t = 1; t < used; ++t) pool.emplace_back(worker, t);
        worker(0);
        for (auto& t : pool) t.join();
        if (failure) std::rethrow_exception(failure);
        std::string text;
        for (const auto& o : outputs) text += o;
        emit(text);
    }
}

}  // namespace osmag::cli
