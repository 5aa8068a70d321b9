// osmag generate against the simple peer (tests/generation/watershed_peer.hpp: distance
// transform + watershed) on rasterised campus floors, with and without tables in the
// rooms: the peer finds the rooms but splits corridors at every door; the doorway-based
// segmentation must win on precision. The peer's figures are pinned as it computes them.
#include <catch2/catch.hpp>

#include "generator/map_generator.hpp"
#include "osmag/generation/compare.hpp"
#include "osmag/generation/rasterize.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/map.hpp"
#include "clutter.hpp"
#include "watershed_peer.hpp"

using namespace osmag::generation;

namespace {

CompareResult score(const osmag::model::Map& truth, const OccupancyGrid& grid, const Segmentation& seg, double level) {
    GenerateOptions options;
    options.origin = truth.graph.frame().origin();
    options.level = osmag::model::level_to_string(level);
    const auto candidate = osmag::model::Map::from_string(
        osmag::io::write_string(floor_document(grid, seg, options)), "candidate.osm");
    return compare_level(truth.graph, candidate->graph, level);
}

}  // namespace

TEST_CASE("osmag generate against distance transform + watershed", "[generation][generate][peer]") {
    osmag::mapgen::Layout layout;
    layout.rooms = 5;
    const auto truth = osmag::model::Map::from_string(
        osmag::io::write_string(osmag::mapgen::generate_map(layout).document), "campus.osm");
    struct Expected {
        bool tables;
        double level;
        std::size_t fine, coarse;  // the peer's areas at h-maxima depths 1 and 10 cells
    };
    for (const Expected e : {Expected{false, 1, 71, 31}, Expected{false, 2, 70, 30}, Expected{true, 1, 294, 31},
                             Expected{true, 2, 293, 30}}) {
        INFO("tables " << e.tables << ", level " << e.level);
        auto grid = rasterize_level(truth->graph, e.level).grid;
        if (e.tables) osmag::test::add_clutter(grid, truth->graph, e.level, {true, 0.0});
        GenerateOptions options;
        options.origin = truth->graph.frame().origin();
        const auto ours = score(*truth, grid, generate_osmag(grid, options).segmentation, e.level);
        CHECK(ours.room_precision == 1.0);
        CHECK(ours.room_recall == 1.0);
        // Fine markers: every bump of the distance along a corridor or around a table
        // starts a basin, and precision collapses.
        const auto fine = score(*truth, grid, osmag::test::watershed_segmentation(grid, 1.0), e.level);
        CHECK(fine.candidate_areas.size() == e.fine);
        CHECK(fine.room_precision < 0.45);
        // Coarse markers (0.5 m): on these clean drawn floors the peer finds every room too.
        const auto coarse = score(*truth, grid, osmag::test::watershed_segmentation(grid, 10.0), e.level);
        CHECK(coarse.candidate_areas.size() == e.coarse);
        CHECK(coarse.room_precision == 1.0);
    }
}
