// libFuzzer harness: the map_server grid reader. Every input is decoded as an image (PGM or
// PNG, by its first bytes) in each mode, and parsed as map_server YAML text. Only GridError
// may leave the reader; a grid that decodes has width · height cells within the limits, and
// written as map_server files it reads back as the same cells (trinary, 8 bit); its traced
// free space encloses exactly its free cells, simplified keeps every ring's orientation,
// its doorway cuts are within the width asked for, and its faces tile the free space.
#include <cstddef>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "osmag/generation/doorways.hpp"
#include "osmag/generation/free_space.hpp"
#include "osmag/generation/generate.hpp"
#include "osmag/generation/occupancy_grid.hpp"
#include "osmag/generation/simplify.hpp"
#include "osmag/io/writer.hpp"

namespace {

using namespace osmag::generation;

// Small enough that any grid an input can claim stays far below the 2 GB RSS limit.
GridLimits fuzz_limits() {
    GridLimits limits;
    limits.max_side = 4096;
    limits.max_cells = std::uint64_t{1} << 22;
    return limits;
}

void check_segmentation(const OccupancyGrid& grid, const SimplifiedFreeSpace& simple,
                        const std::vector<DoorwayCut>& cuts, std::size_t noise);

void check_round_trip(const OccupancyGrid& grid) {
    const auto files = encode_map_server(grid, "fuzz.pgm");
    const auto back = decode_grid_image(files.pgm, "fuzz.pgm", image_metadata(grid.resolution()), fuzz_limits());
    OSMAG_FUZZ_CHECK(back.width() == grid.width() && back.height() == grid.height());
    OSMAG_FUZZ_CHECK(back.cells() == grid.cells());
}

// The free space of a small decoded grid: every region's rings enclose exactly its cells,
// and the regions hold every free cell of the cleaned mask.
void check_free_space(const OccupancyGrid& grid, std::size_t noise) {
    if (grid.cells().size() > (std::size_t{1} << 16)) return;  // keep inputs fast
    FreeSpaceOptions options;
    options.min_region_cells = noise;
    options.min_obstacle_cells = noise;
    const auto space = trace_free_space(grid, options);
    std::size_t cells = 0;
    for (const auto& region : space.regions) {
        std::int64_t area = signed_area_cells(region.outer);
        OSMAG_FUZZ_CHECK(area > 0);
        for (const auto& hole : region.holes) {
            OSMAG_FUZZ_CHECK(signed_area_cells(hole) < 0);
            area += signed_area_cells(hole);
        }
        OSMAG_FUZZ_CHECK(area == static_cast<std::int64_t>(region.cells));
        OSMAG_FUZZ_CHECK(noise == 0 || region.cells >= noise);
        cells += region.cells;
    }
    std::size_t free_cells = 0;
    for (const auto f : space.free) free_cells += f;
    OSMAG_FUZZ_CHECK(cells == free_cells);
    // Simplified, each ring keeps at least three corners and its orientation.
    SimplifyOptions simplify;
    simplify.tolerance_cells = 0.5 * static_cast<double>(noise);
    const auto simple = simplify_free_space(space, simplify);
    OSMAG_FUZZ_CHECK(simple.regions.size() == space.regions.size());
    OSMAG_FUZZ_CHECK(simple.report.corners_after <= simple.report.corners_before);
    for (const auto& region : simple.regions) {
        OSMAG_FUZZ_CHECK(region.outer.size() >= 3 && twice_signed_area(region.outer) > 0);
        for (const auto& hole : region.holes) OSMAG_FUZZ_CHECK(hole.size() >= 3 && twice_signed_area(hole) < 0);
    }
    DoorwayOptions doorways;
    doorways.max_width_cells = 1.0 + static_cast<double>(noise);
    doorways.min_side_cells = static_cast<double>(noise);
    doorways.max_wall_gap_cells = 3.0 + static_cast<double>(noise);
    doorways.min_wall_run_cells = static_cast<double>(noise);
    const auto cuts = doorway_cuts(simple, doorways);
    for (const auto& cut : cuts) {
        OSMAG_FUZZ_CHECK(cut.region < simple.regions.size() && cut.a != cut.b);
        OSMAG_FUZZ_CHECK(cut.width_cells > 0 && cut.width_cells <= doorways.max_wall_gap_cells);
    }
    check_segmentation(grid, simple, cuts, noise);
}

// Split into faces (a broken precondition would throw std::logic_error: a finding), the
// faces tile every region exactly, and the floor document writes.
void check_segmentation(const OccupancyGrid& grid, const SimplifiedFreeSpace& simple,
                        const std::vector<DoorwayCut>& cuts, std::size_t noise) {
    SegmentOptions options;
    options.min_area_cells = 3.0 * static_cast<double>(noise);
    const auto seg = segment_free_space(simple, cuts, options);
    std::vector<std::int64_t> twice(simple.regions.size(), 0);
    for (const auto& face : seg.faces) {
        OSMAG_FUZZ_CHECK(face.region < simple.regions.size() && face.twice_area > 0 && face.ring.size() >= 3);
        twice[face.region] += face.twice_area;
    }
    // The faces and the slivers dropped tile every region exactly.
    constexpr std::int64_t scale2 = std::int64_t{subpixel} * subpixel;
    std::int64_t all = 0, expected_all = 0;
    for (std::size_t r = 0; r < simple.regions.size(); ++r) {
        std::int64_t expected = twice_signed_area(simple.regions[r].outer) * scale2;
        for (const auto& hole : simple.regions[r].holes) expected += twice_signed_area(hole) * scale2;
        OSMAG_FUZZ_CHECK(twice[r] <= expected);
        all += twice[r];
        expected_all += expected;
    }
    OSMAG_FUZZ_CHECK(std::abs(static_cast<double>(all) + 2 * seg.report.small_face_cells_dropped * scale2 -
                              static_cast<double>(expected_all)) <= 1e-6 * static_cast<double>(expected_all));
    for (const auto& cut : seg.cuts)
        OSMAG_FUZZ_CHECK(cut.face_left < seg.faces.size() && cut.face_right < seg.faces.size() &&
                         cut.face_left != cut.face_right);
    const auto xml = osmag::io::write_string(floor_document(grid, seg, GenerateOptions{}));
    OSMAG_FUZZ_CHECK(!xml.empty());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const GridLimits limits = fuzz_limits();
    for (const GridMode mode : {GridMode::trinary, GridMode::scale, GridMode::raw}) {
        GridMetadata metadata = image_metadata(0.05);
        metadata.mode = mode;
        metadata.negate = size % 2 == 1;
        try {
            const auto grid = decode_grid_image(bytes, "fuzz", metadata, limits);
            OSMAG_FUZZ_CHECK(grid.width() >= 1 && grid.height() >= 1);
            OSMAG_FUZZ_CHECK(grid.width() <= limits.max_side && grid.height() <= limits.max_side);
            OSMAG_FUZZ_CHECK(grid.cells().size() == static_cast<std::size_t>(grid.width()) * grid.height());
            if (mode == GridMode::trinary) {
                check_round_trip(grid);
                check_free_space(grid, size % 5);
            }
        } catch (const GridError&) {
        }
    }
    try {
        const auto metadata = parse_grid_yaml(bytes, "fuzz/map.yaml");
        OSMAG_FUZZ_CHECK(metadata.resolution > 0 && metadata.free_thresh <= metadata.occupied_thresh);
        OSMAG_FUZZ_CHECK(!metadata.image.empty());
    } catch (const GridError&) {
    }
    return 0;
}
