// libFuzzer harness: reading and building the area graph (references, hierarchy, levels,
// local frame, elevation). Building never throws on map content: only ReadError may leave.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/model/map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto input = osmag::fuzz::split_input(data, size);
    const auto map = osmag::fuzz::load_map(input.xml);
    if (!map) return 0;
    const auto& graph = map->graph;
    // Structural invariants every consumer relies on.
    for (const auto& area : graph.areas()) {
        if (area.parent != osmag::model::no_index) {
            OSMAG_FUZZ_CHECK(area.parent < graph.areas().size());
            OSMAG_FUZZ_CHECK(area.parent != area.index);
        }
        for (const auto child : area.children) OSMAG_FUZZ_CHECK(graph.area(child).parent == area.index);
        for (const auto& point : area.polygon) OSMAG_FUZZ_CHECK(std::isfinite(point.x) && std::isfinite(point.y));
        for (const auto passage : area.passages) OSMAG_FUZZ_CHECK(passage < graph.passages().size());
    }
    // The forest has no cycle: walking up from any area ends within |areas| steps.
    for (const auto& area : graph.areas()) {
        std::size_t steps = 0;
        for (auto at = area.index; at != osmag::model::no_index; at = graph.area(at).parent)
            OSMAG_FUZZ_CHECK(++steps <= graph.areas().size());
    }
    for (const auto& passage : graph.passages())
        for (const auto& point : passage.points) OSMAG_FUZZ_CHECK(std::isfinite(point.x) && std::isfinite(point.y));
    for (const auto leaf : graph.leaves()) OSMAG_FUZZ_CHECK(graph.area(leaf).is_leaf());
    return 0;
}
