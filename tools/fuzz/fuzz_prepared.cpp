// libFuzzer harness: the prepared planner file's reader. Each input patches a valid
// prepared file (of a generated 1 × 2 × 2 grid: stairs, hierarchy, cells; for a point
// robot or, with bit 1 of the first byte, a robot of radius 0.3 m, whose free-space rings
// are stored) — a cut length, then (offset, byte) pairs — and loads it, mostly without
// the payload checksum, so that the structure checks behind it are what is fuzzed; with
// bit 2 of the first byte from a file, in place (the tables view the mapping), else from
// the bytes (copied). Only PreparedError may leave the reader; a planner that loads
// answers a route, a table and its route graph.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "fuzz_support.hpp"
#include "generator/map_generator.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/prepared.hpp"
#include "osmag/planning/profile.hpp"

namespace {

namespace fs = std::filesystem;

/// A valid file every input starts from, prepared once.
std::string prepare_grid(double radius) {
    const fs::path dir = fs::temp_directory_path() / ("osmag-fuzz-prepared-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string map_path = (dir / "grid.osm").string(), path = (dir / "grid.osmagp").string();
    osmag::io::write_file(osmag::mapgen::generate_map({1, 2, 2}).document, map_path, {true});
    const auto map = osmag::model::Map::load(map_path);
    auto profile = *osmag::planning::builtin_profile(radius > 0 ? "wheeled" : "pedestrian");
    profile.radius_m = radius;
    const osmag::planning::Planner planner(map->graph, osmag::planning::make_cost_model(profile));
    planner.save_prepared(path, map_path, {}, true);
    std::ifstream in(path, std::ios::binary);
    std::string data{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    fs::remove_all(dir);
    return data;
}

const std::string& prepared_bytes(bool radius) {
    static const std::string point = prepare_grid(0.0), round = prepare_grid(0.3);
    return radius ? round : point;
}

/// The bytes loaded in place from a file of this process's (rewritten for each input: the
/// planner of the one before is gone by then).
osmag::planning::PreparedPlanner load_in_place(const std::string& bytes, osmag::planning::LoadPreparedOptions options) {
    struct TempFile {
        std::string path =
            (fs::temp_directory_path() / ("osmag-fuzz-in-place-" + std::to_string(::getpid()) + ".osmagp")).string();
        ~TempFile() { std::remove(path.c_str()); }
    };
    static const TempFile file;
    std::ofstream(file.path, std::ios::binary | std::ios::trunc) << bytes;
    options.in_place = true;
    return osmag::planning::Planner::load_prepared(file.path, options);
}

// A point inside leaf `k` (modulo the leaves): its first vertex pulled towards the third.
osmag::planning::PlacePoint place(const osmag::model::AreaGraph& graph, std::size_t k) {
    const auto& leaves = graph.leaves();
    const auto& area = graph.area(leaves[k % leaves.size()]);
    if (area.polygon.size() < 3) return {};
    const auto a = area.polygon[0], c = area.polygon[2];
    return {a.x + 0.3 * (c.x - a.x), a.y + 0.3 * (c.y - a.y), area.levels.empty() ? 0.0 : area.levels.lowest()};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace osmag;
    if (size < 4) return 0;
    // Byte 0: bit 0 verifies the checksum, bit 1 takes the radius file, bit 2 loads in
    // place; bytes 1-3: where to cut (0xffffff: nowhere).
    std::string bytes = prepared_bytes(data[0] & 2);
    const bool verify = data[0] & 1;
    const std::size_t cut = data[1] | (data[2] << 8) | (std::size_t(data[3]) << 16);
    for (std::size_t k = 4; k + 3 <= size; k += 3) {
        const std::size_t at = (data[k] | (data[k + 1] << 8)) * 7 % bytes.size();
        bytes[at] = static_cast<char>(data[k + 2]);
    }
    if (cut != 0xffffff) bytes.resize(cut % (bytes.size() + 1));
    planning::LoadPreparedOptions options;
    options.verify_checksum = verify;
    try {
        const auto loaded = (data[0] & 4) ? load_in_place(bytes, options)
                                          : planning::Planner::load_prepared_bytes(bytes, "fuzz.osmagp", options);
        const auto& graph = loaded.map->graph;
        OSMAG_FUZZ_CHECK(loaded.planner != nullptr);
        if (graph.leaves().empty()) return 0;
        const auto from = place(graph, data[0] >> 3), to = place(graph, size);
        const auto route = loaded.planner->plan(from, to);
        if (route.found) OSMAG_FUZZ_CHECK(route.cost >= 0 && !route.path.empty());
        const auto table = loaded.planner->table({from, to}, {to});
        OSMAG_FUZZ_CHECK(table.cells.size() == 2);
        (void)loaded.planner->route_graph();
        (void)graph.resolve_element("way/" + std::to_string(graph.areas().front().way_id));
    } catch (const planning::PreparedError&) {
    }
    return 0;
}
