// io benchmarks: reading and writing the real map ShanghaiTech_merge_2.osm (865 KB).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"

namespace {

std::string real_map_path() { return std::string(OSMAG_REAL_DATA_DIR) + "/ShanghaiTech_merge_2.osm"; }

bool real_map_present(benchmark::State& state, const std::string& path) {
    if (std::filesystem::exists(path)) return true;
    state.SkipWithError(("real map not found: " + path).c_str());
    return false;
}

/// read_file on the real map: libxml2's SAX2 push parser and the Document it builds
/// (including the document's destruction).
void BM_ReadRealMap(benchmark::State& state) {
    const std::string path = real_map_path();
    if (!real_map_present(state, path)) return;
    for (auto _ : state) {
        auto result = osmag::io::read_file(path);
        benchmark::DoNotOptimize(result.document.nodes.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(std::filesystem::file_size(path)));
}
BENCHMARK(BM_ReadRealMap)->Unit(benchmark::kMillisecond);

/// write_string of the real map as read (byte-identical to the file).
void BM_WriteRealMap(benchmark::State& state) {
    const std::string path = real_map_path();
    if (!real_map_present(state, path)) return;
    const auto result = osmag::io::read_file(path);
    std::size_t bytes = 0;
    for (auto _ : state) {
        const std::string text = osmag::io::write_string(result.document);
        bytes = text.size();
        benchmark::DoNotOptimize(text.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_WriteRealMap)->Unit(benchmark::kMillisecond);

}  // namespace
