// Shared by the benchmark files: the real map they measure on.
#pragma once

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "osmag/model/map.hpp"

namespace osmag::bench {

inline std::string real_map_path() { return std::string(OSMAG_REAL_DATA_DIR) + "/ShanghaiTech_merge_2.osm"; }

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
