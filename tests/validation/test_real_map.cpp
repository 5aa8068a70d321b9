// What the validator must find on the real map ShanghaiTech_merge_2.osm (see
// ../shared/data/real/README.md), pinned by exact counts and element ids.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "helpers.hpp"
#include "support/support.hpp"

using osmag::Severity;
using osmag::test::code_counts;
using osmag::test::validate_file;
using osmag::test::with_code;

namespace {
std::set<std::string> first_elements(const std::vector<const osmag::Diagnostic*>& found) {
    std::set<std::string> ids;
    for (const auto* d : found) ids.insert(d->elements.at(0));
    return ids;
}
std::size_t with_severity(const std::vector<const osmag::Diagnostic*>& found, Severity severity) {
    return static_cast<std::size_t>(
        std::count_if(found.begin(), found.end(), [&](const auto* d) { return d->severity == severity; }));
}
}  // namespace

TEST_CASE("real map: counts per code", "[validation][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto v = validate_file(path);
    const std::map<std::string, std::size_t> expected{
        {"area.near_duplicate_node", 2},
        {"area.repeated_vertex", 1},
        {"graph.disconnected", 4},
        {"graph.isolated_area", 42},
        {"hierarchy.child_outside_parent", 34},
        {"hierarchy.leaf_type_parent", 1},
        {"hierarchy.level_mismatch", 3},
        {"overlap.contained", 238},
        {"overlap.unrelated", 7},
        {"passage.child_parent", 2},
        {"passage.node_off_boundary", 10},
        {"passage.not_on_shared_boundary", 6},
        {"reference.dangling", 58},
        {"vertical.unlinked", 10},
    };
    CHECK(code_counts(v->diagnostics) == expected);
    CHECK(v->diagnostics.count(Severity::error) == 107);
    CHECK(v->diagnostics.count(Severity::warning) == 70);
    CHECK(v->diagnostics.count(Severity::info) == 241);
}

TEST_CASE("real map: the known defects", "[validation][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto v = validate_file(path);
    const auto& d = v->diagnostics;

    // F1-cor-1a repeats node -291062.
    const auto repeated = with_code(d, "area.repeated_vertex");
    REQUIRE(repeated.size() == 1);
    CHECK(repeated[0]->elements == std::vector<std::string>{"way/-179000", "node/-291062"});

    // Parent -125797 does not exist (two areas name it); 56 passages name out / out1.
    const auto dangling = with_code(d, "reference.dangling");
    std::size_t parents = 0, passages = 0;
    for (const auto* x : dangling) {
        if (x->message.find("osmAG:parent '-125797'") != std::string::npos) ++parents;
        if (x->message.find("'out'") != std::string::npos || x->message.find("'out1'") != std::string::npos)
            ++passages;
    }
    CHECK(parents == 2);
    CHECK(passages == 56);

    // Three level-1 areas whose parent E1c-F2 (way -177907) is on level 2.
    const auto levels = with_code(d, "hierarchy.level_mismatch");
    CHECK(first_elements(levels) == std::set<std::string>{"way/-177990", "way/-178009", "way/-178014"});
    for (const auto* x : levels) CHECK(x->elements.at(1) == "way/-177907");

    // Children outside their parent: 32 by more than 1 cm, 2 within it; up to ~50 m.
    const auto outside = with_code(d, "hierarchy.child_outside_parent");
    CHECK(with_severity(outside, Severity::error) == 32);
    CHECK(with_severity(outside, Severity::warning) == 2);
    double farthest = 0;
    std::string farthest_child;
    for (const auto* x : outside) {
        REQUIRE(x->value("distance_m"));
        REQUIRE(x->value("area_m2"));
        CHECK(*x->value("area_m2") > 0.0);
        if (*x->value("distance_m") > farthest) farthest = *x->value("distance_m"), farthest_child = x->elements[0];
    }
    CHECK(farthest == Approx(49.76).margin(0.01));
    CHECK(farthest_child == "way/-178015");

    // Passage 237 (way -179257) is ~20 m from E1b-F1-08 (way -177999).
    const auto off = with_code(d, "passage.node_off_boundary");
    const auto p237 = std::find_if(off.begin(), off.end(), [](const auto* x) { return x->elements[0] == "way/-179257"; });
    REQUIRE(p237 != off.end());
    CHECK((*p237)->elements[1] == "way/-177999");
    CHECK((*p237)->severity == Severity::error);
    CHECK(*(*p237)->value("distance_m") == Approx(20.46).margin(0.01));
    CHECK(with_severity(off, Severity::error) == 6);
    CHECK(with_severity(off, Severity::warning) == 4);  // nodes off by less than 1 cm

    // Nodes on both polygons, but not along a shared edge.
    CHECK(first_elements(with_code(d, "passage.not_on_shared_boundary")) ==
          std::set<std::string>{"way/-179329", "way/-179338", "way/-179376", "way/-179391", "way/-179401",
                                "way/-179429"});

    // The leaf graph: a main component of 196 areas, four others, 42 isolated areas.
    std::multiset<double> sizes;
    for (const auto* x : with_code(d, "graph.disconnected")) {
        sizes.insert(*x->value("component_size"));
        CHECK(*x->value("largest_component_size") == 196.0);
        CHECK(*x->value("components") == 47.0);
    }
    CHECK(sizes == std::multiset<double>{2, 3, 3, 15});

    // Stacked stair rooms E1-ST-0x (and E1-P1/2, E1-S1) are not linked between floors;
    // the elevators E2-P3/E2-P4 are (through level-2 passages) and are not reported.
    const auto unlinked = with_code(d, "vertical.unlinked");
    CHECK(unlinked.size() == 10);
    for (const auto* x : unlinked) CHECK(x->elements.size() == 2);
}

TEST_CASE("real map: selecting checks", "[validation][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    osmag::validation::ValidationOptions options;
    options.checks = osmag::validation::split_patterns("hierarchy.*,-hierarchy.leaf_type_parent");
    const auto v = validate_file(path, options);
    CHECK(code_counts(v->diagnostics) == std::map<std::string, std::size_t>{
                                             {"hierarchy.child_outside_parent", 34}, {"hierarchy.level_mismatch", 3}});
    options.checks = {"-graph.*", "-overlap.*"};
    const auto w = validate_file(path, options);
    CHECK(w->diagnostics.count("graph.isolated_area") == 0);
    CHECK(w->diagnostics.count("overlap.contained") == 0);
    CHECK(w->diagnostics.count("reference.dangling") == 58);
}

TEST_CASE("real map SIST_1 (name references) validates without trouble", "[validation][real]") {
    REAL_MAP_OR_SKIP(path, "SIST_1.osm");
    const auto v = validate_file(path);
    CHECK(v->diagnostics.count("area.self_intersection") == 20);
    CHECK(v->diagnostics.count("area.not_closed") == 3);
    CHECK(v->diagnostics.count("reference.ambiguous") == 7);
    CHECK(v->diagnostics.count(Severity::error) == 94);
}
