// libFuzzer harness: reading, building and every validation check (exact predicates,
// CGAL Boolean operations for measured overlaps) on a fuzzed map.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/model/map.hpp"
#include "osmag/validation/validator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto input = osmag::fuzz::split_input(data, size);
    const auto map = osmag::fuzz::load_map(input.xml);
    if (!map) return 0;
    // Large maps (the real ones) validate in well over the 1 s per input under ASan and
    // teach the fuzzer nothing a small map does not: the geometry of a few areas is what
    // is being fuzzed. The real maps are validated by the test suite.
    if (map->graph.areas().size() > 64) return 0;
    osmag::validation::ValidationOptions options;
    // The query bytes choose tolerances too (0 is the exact edge case).
    if (input.query_size >= 1) {
        const std::uint8_t mode = input.query[0];
        options.measure_areas = (mode & 1) == 0;
        options.outside_tolerance_m = (mode & 2) ? 0.0 : 0.01;
        options.boundary_tolerance_m = (mode & 4) ? 0.0 : 0.01;
        options.duplicate_tolerance_m = (mode & 8) ? 0.0 : 0.01;
    }
    // Measuring overlaps (exact Boolean operations) of a campus-sized map takes ~0.6 s CPU
    // under ASan, close to the 1 s timeout on a busy machine: measured on small maps only;
    // the exact yes/no decisions run on every map.
    if (map->graph.areas().size() > 24) options.measure_areas = false;
    const auto diagnostics = osmag::validation::validate(map->graph, map->diagnostics, options);
    for (const auto& diagnostic : diagnostics) OSMAG_FUZZ_CHECK(!diagnostic.code.empty());
    return 0;
}
