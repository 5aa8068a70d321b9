// Shared by the benchmark files: the real map they measure on.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "osmag/model/map.hpp"

namespace osmag::bench {

inline std::string real_map_path() { return std::string(OSMAG_REAL_DATA_DIR) + "/ShanghaiTech_merge_2.osm"; }

/// The process's peak resident set (VmHWM) in KiB, 0 when unknown.
inline std::size_t peak_rss_kib() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stoul(line.substr(6));
    return 0;
}

/// The real map with its model, or nullptr after marking the benchmark skipped.
inline std::unique_ptr<model::Map> load_real_map(benchmark::State& state) {
    const std::string path = real_map_path();
    if (!std::filesystem::exists(path)) {
        state.SkipWithError(("real map not found: " + path).c_str());
        return nullptr;
    }
    return model::Map::load(path);
}

}  // namespace osmag::bench
