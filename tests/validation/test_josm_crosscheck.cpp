// Cross-check against JOSM's own validator: every geometry finding that JOSM (Debian
// package josm 0.0.svn18646, `java -jar josm.jar validate -i MAP -o OUT.geojson`) reports
// on the real maps must be covered by an osmag diagnostic on the same element(s), or be
// shown (by an assertion on the map) not to be a defect in osmAG. How the stored JOSM
// output was made, and the table of findings: docs/josm-crosscheck.md.
//
// JOSM renumbers negative ids it cannot keep (file ids that are not in descending order,
// a duplicated id), so its "@id" is not trusted: each JOSM feature is resolved to the
// file's elements by exact coordinates (and, for ways, equal tags).
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "helpers.hpp"
#include "support/support.hpp"

namespace {

using nlohmann::json;
using osmag::io::Document;
using osmag::io::ElementId;

/// One JOSM error: its test, message and the features of the primitives it highlights.
struct JosmFinding {
    std::string test;
    std::string message;
    std::vector<json> features;
};

/// JOSM writes one GeoJSON FeatureCollection per error, each line prefixed by an ASCII
/// record separator (RFC 8142, "for MapRoulette"). The first feature carries the message.
std::vector<JosmFinding> read_josm(const std::string& path) {
    std::vector<JosmFinding> findings;
    std::istringstream lines(osmag::test::read_text(path));
    std::string line;
    while (std::getline(lines, line)) {
        const auto start = line.find('{');
        if (start == std::string::npos) continue;
        const json collection = json::parse(line.substr(start));
        const auto& features = collection.at("features");
        const auto& first = features.at(0).at("properties");
        findings.push_back({first.at("test").get<std::string>(), first.at("message").get<std::string>(),
                            std::vector<json>(features.begin(), features.end())});
    }
    return findings;
}

/// What kind of JOSM finding this is (docs/josm-crosscheck.md has the table).
enum class Kind { geometry, not_geometry };
Kind kind_of(const JosmFinding& f) {
    static const std::set<std::string> geometry_tests{"Duplicated nodes", "Duplicated way nodes", "Duplicated ways",
                                                      "Self-intersecting ways", "Overlapping ways",
                                                      "Crossing ways", "Unclosed Ways", "Overlapping areas"};
    return geometry_tests.count(f.test) ? Kind::geometry : Kind::not_geometry;
}

std::vector<std::string> split_levels(std::optional<std::string_view> level) {
    std::vector<std::string> levels;
    if (!level) return levels;
    std::string part;
    std::istringstream in{std::string(*level)};
    while (std::getline(in, part, ';')) levels.push_back(part);
    return levels;
}

/// The map as read, with lookups from JOSM's coordinates back to the file's elements.
class MapIndex {
public:
    explicit MapIndex(const Document& document) : document_(document) {
        for (const auto& node : document.nodes)
            if (!node.deleted() && node.valid_coordinates) nodes_at_[{node.lat, node.lon}].insert(node.id);
        for (const auto& way : document.ways) {
            if (way.deleted()) continue;
            for (auto id : way.nodes) ways_of_node_[id].insert(way.id);
        }
    }

    /// File nodes exactly at a GeoJSON point [lon, lat].
    std::set<ElementId> nodes_at(const json& coordinates) const {
        const auto found = nodes_at_.find({coordinates.at(1).get<double>(), coordinates.at(0).get<double>()});
        return found == nodes_at_.end() ? std::set<ElementId>{} : found->second;
    }

    /// File ways whose node positions are exactly the LineString's and whose tags are the
    /// feature's tag properties (JOSM adds @id, message, code, ... to the first feature).
    std::set<ElementId> ways_matching(const json& feature) const {
        static const std::set<std::string> josm_keys{"@id", "message", "code", "fixable",
                                                     "severity", "severityInteger", "test"};
        std::map<std::string, std::string> tags;
        for (const auto& [key, value] : feature.at("properties").items())
            if (!josm_keys.count(key)) tags[key] = value.get<std::string>();
        const auto& line = feature.at("geometry").at("coordinates");
        std::set<ElementId> matches;
        for (const auto& way : document_.ways) {
            if (way.deleted() || way.nodes.size() != line.size()) continue;
            std::map<std::string, std::string> way_tags;
            for (const auto& tag : way.tags) way_tags[std::string(tag.key)] = tag.value;
            if (way_tags != tags) continue;
            bool same = true;
            for (std::size_t i = 0; same && i < line.size(); ++i) {
                const auto* node = document_.find_node(way.nodes[i]);
                same = node && node->lat == line[i].at(1).get<double>() && node->lon == line[i].at(0).get<double>();
            }
            if (same) matches.insert(way.id);
        }
        return matches;
    }

    /// Resolves every feature of a finding; REQUIREs that each one resolves.
    std::vector<std::set<ElementId>> resolve(const JosmFinding& finding) const {
        std::vector<std::set<ElementId>> resolved;
        for (const auto& feature : finding.features) {
            const auto type = feature.at("geometry").at("type").get<std::string>();
            auto ids = type == "Point" ? nodes_at(feature.at("geometry").at("coordinates")) : ways_matching(feature);
            INFO(finding.test << " / " << finding.message << ": " << feature.at("properties").at("@id"));
            REQUIRE(!ids.empty());
            resolved.push_back(std::move(ids));
        }
        return resolved;
    }

    /// How often `way` runs along the segment given as a GeoJSON line of two points (either direction).
    std::size_t segment_count(ElementId way_id, const json& segment) const {
        REQUIRE(segment.size() == 2);
        const auto at = [&](ElementId node, const json& point) {
            const auto* n = document_.find_node(node);
            return n && n->lat == point.at(1).get<double>() && n->lon == point.at(0).get<double>();
        };
        const auto& nodes = way(way_id).nodes;
        std::size_t count = 0;
        for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
            if ((at(nodes[i], segment[0]) && at(nodes[i + 1], segment[1])) ||
                (at(nodes[i], segment[1]) && at(nodes[i + 1], segment[0])))
                ++count;
        return count;
    }

    const osmag::io::Way& way(ElementId id) const { return *document_.find_way(id); }
    bool is_osmag_element(ElementId way_id) const { return way(way_id).tag("osmAG:type").has_value(); }

    /// Levels of the osmAG ways through a node; `known` false when one of them has none.
    std::set<std::string> levels_at(ElementId node, bool& known) const {
        std::set<std::string> levels;
        known = true;
        const auto found = ways_of_node_.find(node);
        if (found == ways_of_node_.end()) return levels;
        for (auto way_id : found->second) {
            if (!is_osmag_element(way_id)) continue;
            const auto parts = split_levels(way(way_id).tag("level"));
            if (parts.empty()) known = false;
            levels.insert(parts.begin(), parts.end());
        }
        return levels;
    }

private:
    const Document& document_;
    std::map<std::pair<double, double>, std::set<ElementId>> nodes_at_;
    std::map<ElementId, std::set<ElementId>> ways_of_node_;
};

/// How a JOSM geometry finding relates to osmag's output.
struct Verdict {
    enum class Outcome { covered, not_a_defect, uncovered } outcome = Outcome::uncovered;
    std::string reason;  ///< the osmag code that covers it, or why it is no defect in osmAG
};

std::string way_ref(ElementId id) { return "way/" + std::to_string(id); }
std::string node_ref(ElementId id) { return "node/" + std::to_string(id); }

/// First diagnostic with one of `codes` that names every element of `refs`.
const osmag::Diagnostic* find_diagnostic(const osmag::Diagnostics& diagnostics, const std::set<std::string>& codes,
                                         const std::vector<std::string>& refs) {
    for (const auto& d : diagnostics) {
        if (!codes.count(d.code)) continue;
        if (std::all_of(refs.begin(), refs.end(), [&](const std::string& ref) {
                return std::find(d.elements.begin(), d.elements.end(), ref) != d.elements.end();
            }))
            return &d;
    }
    return nullptr;
}

Verdict covered_by(const osmag::Diagnostic* d) {
    return d ? Verdict{Verdict::Outcome::covered, d->code} : Verdict{};
}

std::vector<ElementId> osmag_ways(const MapIndex& index, const std::vector<std::set<ElementId>>& resolved) {
    std::vector<ElementId> ways;
    for (const auto& ids : resolved)
        for (auto id : ids)
            if (index.is_osmag_element(id)) ways.push_back(id);
    return ways;
}

Verdict judge(const JosmFinding& finding, const MapIndex& index, const osmag::Diagnostics& diagnostics) {
    const auto resolved = finding.test == "Overlapping ways" ? std::vector<std::set<ElementId>>{} : index.resolve(finding);
    const auto single = [&](std::size_t i) {
        REQUIRE(resolved.at(i).size() == 1);
        return *resolved[i].begin();
    };

    if (finding.test == "Duplicated way nodes" || finding.test == "Self-intersecting ways") {
        // A way and the node it passes twice.
        REQUIRE(resolved.size() == 2);
        return covered_by(find_diagnostic(diagnostics, {"area.repeated_vertex", "area.self_intersection", "area.spike"},
                                          {way_ref(single(0)), node_ref(single(1))}));
    }
    if (finding.test == "Overlapping ways") {
        // "Way contains segment twice": the way, then each segment it runs along twice
        // (JOSM writes a highlighted segment as a two-node way with a new id).
        const auto way = index.ways_matching(finding.features.at(0));
        REQUIRE(way.size() == 1);
        const auto area = *way.begin();
        for (std::size_t i = 1; i < finding.features.size(); ++i)
            CHECK(index.segment_count(area, finding.features[i].at("geometry").at("coordinates")) == 2);
        return covered_by(find_diagnostic(diagnostics, {"area.self_intersection", "area.spike"}, {way_ref(area)}));
    }
    if (finding.test == "Duplicated nodes") {
        // Two distinct nodes JOSM rounds to the same position (its 1e-7 degree grid).
        REQUIRE(resolved.size() == 2);
        const auto a = single(0), b = single(1);
        for (auto node : {a, b})
            for (const auto& d : diagnostics)
                if (std::find(d.elements.begin(), d.elements.end(), node_ref(node)) != d.elements.end())
                    return {Verdict::Outcome::covered, d.code};
        bool known_a = false, known_b = false;
        const auto levels_a = index.levels_at(a, known_a), levels_b = index.levels_at(b, known_b);
        std::vector<std::string> common;
        std::set_intersection(levels_a.begin(), levels_a.end(), levels_b.begin(), levels_b.end(),
                              std::back_inserter(common));
        if (known_a && known_b && common.empty())
            return {Verdict::Outcome::not_a_defect, "nodes of areas on different levels"};
        return {};
    }
    if (finding.test == "Duplicated ways") {
        // "Duplicated ways": same nodes and tags; "Ways with same position": same positions.
        REQUIRE(resolved.size() == 2);
        const auto areas = osmag_ways(index, resolved);
        if (areas.empty()) return {Verdict::Outcome::not_a_defect, "ways without osmAG:type (not in the map)"};
        REQUIRE(areas.size() == 2);
        const auto a = split_levels(index.way(areas[0]).tag("level"));
        const auto b = split_levels(index.way(areas[1]).tag("level"));
        const bool disjoint = !a.empty() && !b.empty() &&
                              std::none_of(a.begin(), a.end(), [&](const std::string& level) {
                                  return std::find(b.begin(), b.end(), level) != b.end();
                              });
        if (disjoint) return {Verdict::Outcome::not_a_defect, "the same outline on different levels"};
        return covered_by(find_diagnostic(diagnostics, {"overlap.siblings", "overlap.unrelated", "overlap.contained",
                                                        "passage.duplicate"},
                                          {way_ref(areas[0]), way_ref(areas[1])}));
    }
    return {};  // a geometry test this cross-check has no rule for: uncovered until it has one
}

/// A real map, osmag's diagnostics on it and JOSM's findings, computed once per map.
struct CrossCheck {
    std::unique_ptr<osmag::test::Validated> validated;
    std::unique_ptr<MapIndex> index;
    std::vector<JosmFinding> josm;
};

const CrossCheck& cross_check(const std::string& path, const std::string& map_name) {
    static std::map<std::string, std::unique_ptr<CrossCheck>> cache;
    auto& entry = cache[map_name];
    if (!entry) {
        entry.reset(new CrossCheck);
        entry->validated = osmag::test::validate_file(path);
        entry->index.reset(new MapIndex(entry->validated->document));
        entry->josm = read_josm(osmag::test::fixture("validation/josm/" + map_name + ".josm.geojson"));
    }
    return *entry;
}

using Counts = std::map<std::string, std::size_t>;

struct Tally {
    Counts geometry;      ///< "test / message" → count
    Counts not_geometry;  ///< "test / message" → count
    Counts verdicts;      ///< "outcome: reason" → count
    std::vector<std::string> uncovered;
};

Tally tally(const CrossCheck& check) {
    Tally t;
    for (const auto& finding : check.josm) {
        const auto name = finding.test + " / " + finding.message;
        if (kind_of(finding) == Kind::not_geometry) {
            ++t.not_geometry[name];
            continue;
        }
        ++t.geometry[name];
        const auto verdict = judge(finding, *check.index, check.validated->diagnostics);
        switch (verdict.outcome) {
        case Verdict::Outcome::covered: ++t.verdicts["covered: " + verdict.reason]; break;
        case Verdict::Outcome::not_a_defect: ++t.verdicts["no defect: " + verdict.reason]; break;
        case Verdict::Outcome::uncovered: {
            std::string ids;
            for (const auto& feature : finding.features)
                ids += " " + feature.at("properties").at("@id").get<std::string>();
            t.uncovered.push_back(name + " (JOSM ids" + ids + ")");
            ++t.verdicts["uncovered"];
            break;
        }
        }
    }
    return t;
}

}  // namespace

TEST_CASE("JOSM cross-check ShanghaiTech_merge_2: JOSM's findings by type", "[validation][real][josm]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto& check = cross_check(path, "ShanghaiTech_merge_2");
    CHECK(check.josm.size() == 2740);
    const auto t = tally(check);
    CHECK(t.geometry == Counts{{"Duplicated nodes / Mixed type duplicated nodes", 1},
                               {"Duplicated nodes / Other duplicated nodes", 2},
                               {"Duplicated way nodes / Duplicated way nodes", 1},
                               {"Duplicated ways / Duplicated ways", 1},
                               {"Duplicated ways / Ways with same position", 103},
                               {"Self-intersecting ways / Self-intersecting ways", 1}});
    CHECK(t.not_geometry == Counts{{"Similarly named ways / Similarly named ways", 2456},
                                   {"Tag checker (MapCSS based) / missing tag", 14},
                                   {"Untagged and unconnected nodes / Unconnected nodes without physical tags", 114},
                                   {"Untagged, empty and one node ways / Untagged ways", 47}});
}

TEST_CASE("JOSM cross-check ShanghaiTech_merge_2: how osmag covers each geometry finding",
          "[validation][real][josm]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto& check = cross_check(path, "ShanghaiTech_merge_2");
    const auto t = tally(check);
    // Node -286949, 0.85 mm off E1-ST-08, is named by passage.node_off_boundary and by
    // area.near_duplicate_node (with node -287000); the first in report order covers it.
    CHECK(t.verdicts == Counts{{"covered: area.repeated_vertex", 2},
                               {"no defect: nodes of areas on different levels", 1},
                               {"no defect: the same outline on different levels", 103},
                               {"no defect: ways without osmAG:type (not in the map)", 1},
                               {"covered: area.near_duplicate_node", 2}});
    // Every geometry finding is covered. The last one to be: the building outline (no
    // level) and the level-1 structure E1d-F1 have corners 0.54 mm apart (nodes -287203 /
    // -287182), which area.near_duplicate_node reports.
    CHECK(t.uncovered.empty());
    CHECK(find_diagnostic(check.validated->diagnostics, {"area.near_duplicate_node"},
                          {"node/-287203", "node/-287182"}) != nullptr);
    // F1-cor-1a (file way -179000; JOSM renumbered it -179006) repeats node -291062: JOSM
    // reports it twice (duplicated way node, and self-intersection at that node).
    const auto* repeated = find_diagnostic(check.validated->diagnostics, {"area.repeated_vertex"},
                                           {"way/-179000", "node/-291062"});
    CHECK(repeated != nullptr);
}

TEST_CASE("JOSM cross-check SIST_1: JOSM's findings by type", "[validation][real][josm]") {
    REAL_MAP_OR_SKIP(path, "SIST_1.osm");
    const auto& check = cross_check(path, "SIST_1");
    CHECK(check.josm.size() == 2642);
    const auto t = tally(check);
    CHECK(t.geometry == Counts{{"Duplicated nodes / Mixed type duplicated nodes", 1},
                               {"Duplicated nodes / Other duplicated nodes", 2},
                               {"Duplicated ways / Duplicated ways", 2},
                               {"Duplicated ways / Ways with same position", 82},
                               {"Overlapping ways / Way contains segment twice", 2},
                               {"Self-intersecting ways / Self-intersecting ways", 2}});
    CHECK(t.not_geometry == Counts{{"Similarly named ways / Similarly named ways", 2469},
                                   {"Tag checker (MapCSS based) / missing tag", 1},
                                   {"Untagged and unconnected nodes / Unconnected nodes without physical tags", 13},
                                   {"Untagged, empty and one node ways / Untagged ways", 68}});
}

TEST_CASE("JOSM cross-check SIST_1: how osmag covers each geometry finding", "[validation][real][josm]") {
    REAL_MAP_OR_SKIP(path, "SIST_1.osm");
    const auto& check = cross_check(path, "SIST_1");
    const auto t = tally(check);
    CHECK(t.verdicts == Counts{{"covered: area.self_intersection", 4},
                               {"no defect: nodes of areas on different levels", 1},
                               {"no defect: the same outline on different levels", 82},
                               {"no defect: ways without osmAG:type (not in the map)", 2},
                               {"covered: area.near_duplicate_node", 2}});
    // As on the merged map (file nodes -283432 / -283411: JOSM shifted SIST_1's node ids
    // by one after the duplicated root node -282940).
    CHECK(t.uncovered.empty());
    CHECK(find_diagnostic(check.validated->diagnostics, {"area.near_duplicate_node"},
                          {"node/-283432", "node/-283411"}) != nullptr);
    // The corridors E1b-F1-COR-01 / E1b-F2-COR-01 run over their first two edges again
    // instead of closing: osmag also says they are not closed.
    for (const char* corridor : {"way/-174982", "way/-174777"}) {
        INFO(corridor);
        CHECK(find_diagnostic(check.validated->diagnostics, {"area.not_closed"}, {corridor}) != nullptr);
    }
}
