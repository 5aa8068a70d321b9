// The cost tables in the prepared file's chunks (TraversalCosts::save with tables per
// chunk, SharedLoad): read back on two threads they are the computed tables, and a
// damaged chunk gives the error one thread reading in order gives.
#include <catch2/catch.hpp>

#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "generator/map_generator.hpp"
#include "osmag/core/binary.hpp"
#include "osmag/costs/traversal_costs.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/map.hpp"
#include "support/support.hpp"

using namespace osmag;
using costs::TraversalCosts;

namespace {

/// Where each chunk's tag is in `bytes` (the tables' bytes never spell it on these maps:
/// the count is checked against the tables).
std::vector<std::size_t> chunk_offsets(const std::string& bytes) {
    std::vector<std::size_t> at;
    for (std::size_t k = bytes.find("CTAB"); k != std::string::npos; k = bytes.find("CTAB", k + 4)) at.push_back(k);
    return at;
}

/// begin_load, a second thread reading chunks beside this one, finish_load.
TraversalCosts load_on_two_threads(const std::string& bytes, const model::AreaGraph& graph) {
    BinaryReader in(bytes.data(), bytes.size(), "costs");
    const auto shared = TraversalCosts::begin_load(in, graph);
    std::thread helper([&shared] { TraversalCosts::read_chunks(*shared); });
    TraversalCosts loaded;
    try {
        loaded.finish_load(*shared);
    } catch (...) {
        helper.join();
        throw;
    }
    helper.join();
    return loaded;
}

std::string serial_error(const std::string& bytes, const model::AreaGraph& graph) {
    try {
        BinaryReader in(bytes.data(), bytes.size(), "costs");
        TraversalCosts().load(in, graph);
    } catch (const ArchiveError& e) {
        return e.what();
    }
    return "loaded";
}

std::string two_thread_error(const std::string& bytes, const model::AreaGraph& graph) {
    try {
        load_on_two_threads(bytes, graph);
    } catch (const ArchiveError& e) {
        return e.what();
    }
    return "loaded";
}

void check_same_tables(const TraversalCosts& a, const TraversalCosts& b) {
    REQUIRE(a.areas().size() == b.areas().size());
    for (std::size_t k = 0; k < a.areas().size(); ++k) {
        const auto& x = a.areas()[k];
        const auto& y = b.areas()[k];
        INFO("table " << k << ", area " << x.area);
        REQUIRE(x.area == y.area);
        CHECK(b.of(x.area).area == x.area);
        CHECK(x.passages == y.passages);
        CHECK(x.crossing_points == y.crossing_points);
        REQUIRE(x.crossing_sites.size() == y.crossing_sites.size());
        for (std::size_t i = 0; i < x.crossing_sites.size(); ++i) {
            CHECK(x.crossing_sites[i].a == y.crossing_sites[i].a);
            CHECK(x.crossing_sites[i].b == y.crossing_sites[i].b);
            CHECK(x.crossing_sites[i].t == y.crossing_sites[i].t);
        }
        CHECK(x.passage_status == y.passage_status);
        CHECK(x.matrix == y.matrix);
        CHECK(x.reasons == y.reasons);
        CHECK(x.problems.size() == y.problems.size());
        CHECK(x.has_paths() == y.has_paths());
    }
    CHECK(a.stats().pairs == b.stats().pairs);
    CHECK(a.stats().unreachable_pairs == b.stats().unreachable_pairs);
    CHECK(a.stats().unreachable_by_reason == b.stats().unreachable_by_reason);
}

}  // namespace

TEST_CASE("cost tables in chunks read back on two threads are the computed ones", "[costs][prepared][threads]") {
    const auto map = model::Map::from_string(io::write_string(mapgen::generate_map({2, 2, 6}).document), "campus.osm");
    const auto& graph = map->graph;
    TraversalCosts computed;
    computed.compute(graph);
    const std::size_t tables = computed.areas().size();
    REQUIRE(tables > 40);
    for (const std::size_t per_chunk : {std::size_t{1}, std::size_t{2}, std::size_t{7}, tables - 1, tables,
                                        std::size_t{2048}}) {
        INFO(per_chunk << " tables per chunk of " << tables);
        BinaryWriter out;
        computed.save(out, per_chunk);
        CHECK(chunk_offsets(out.bytes()).size() == (tables + per_chunk - 1) / per_chunk);
        for (int round = 0; round < 5; ++round) check_same_tables(computed, load_on_two_threads(out.bytes(), graph));
        BinaryReader in(out.bytes().data(), out.bytes().size(), "costs");
        TraversalCosts serial;
        serial.load(in, graph);
        check_same_tables(computed, serial);
    }
    BinaryWriter out;
    CHECK_THROWS_AS(computed.save(out, 0), std::invalid_argument);
}

TEST_CASE("a damaged chunk of cost tables is reported as one thread reading in order reports it",
          "[costs][prepared][threads]") {
    const auto map = model::Map::from_string(io::write_string(mapgen::generate_map({2, 2, 6}).document), "campus.osm");
    const auto& graph = map->graph;
    TraversalCosts computed;
    computed.compute(graph);
    BinaryWriter out;
    computed.save(out, 1);  // a chunk per table
    const std::string bytes = out.bytes();
    const auto chunks = chunk_offsets(bytes);
    REQUIRE(chunks.size() == computed.areas().size());
    // A chunk's table starts with its area (after the tag and the length): one out of range.
    const auto with_bad_area = [&](std::string damaged, std::size_t chunk) {
        const std::uint32_t absurd = 0xfffffff0u;
        std::memcpy(&damaged[chunks[chunk] + 12], &absurd, sizeof absurd);
        return damaged;
    };
    const std::string both = with_bad_area(with_bad_area(bytes, 5), chunks.size() - 3);
    const std::string first = serial_error(both, graph);
    CHECK_THAT(first, Catch::Contains("section CTAB 6 of ") && Catch::Contains("cost table area"));
    // The same message as when only the earlier chunk is damaged: the later one is not the one reported.
    CHECK(first == serial_error(with_bad_area(bytes, 5), graph));
    CHECK(first != serial_error(with_bad_area(bytes, chunks.size() - 3), graph));
    for (int round = 0; round < 40; ++round) REQUIRE(two_thread_error(both, graph) == first);

    // The header's counts must match the chunks.
    const std::size_t per_chunk_at = 28;  // after radius, snap distance, stored paths and the table count
    std::uint32_t per_chunk = 0;
    std::memcpy(&per_chunk, bytes.data() + per_chunk_at, sizeof per_chunk);
    REQUIRE(per_chunk == 1);
    const auto claiming = [&](std::uint32_t claimed) {
        std::string damaged = bytes;
        std::memcpy(&damaged[per_chunk_at], &claimed, sizeof claimed);
        return damaged;
    };
    CHECK_THAT(two_thread_error(claiming(0), graph), Catch::Contains("no cost tables per chunk"));
    // Two tables per chunk: half the chunks are looked for, then the rest is not the counts.
    CHECK_THAT(two_thread_error(claiming(2), graph), Catch::Contains("corrupt"));
    CHECK(two_thread_error(claiming(2), graph) == serial_error(claiming(2), graph));

    // A chunk in place of another (where the alignment is the same): its area twice.
    std::size_t j = 2;
    while (j < chunks.size() && (chunks[j] - chunks[0]) % 8 != 0) ++j;
    REQUIRE(j + 1 < chunks.size());
    const std::string twice = bytes.substr(0, chunks[j]) + bytes.substr(chunks[0], chunks[1] - chunks[0]) +
                              bytes.substr(chunks[j + 1]);
    CHECK_THAT(two_thread_error(twice, graph), Catch::Contains("two cost tables for one area"));
}
