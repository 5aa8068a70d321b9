#include <catch2/catch.hpp>

#include "osmag/core/diagnostic.hpp"

using osmag::Diagnostic;
using osmag::Diagnostics;
using osmag::Severity;

TEST_CASE("Diagnostics count by severity and by code", "[core]") {
    Diagnostics list;
    list.add({"area.not_closed", Severity::error, "way/-1 is not closed", {"way/-1"}, "a.osm", 3, {}, {}, {}});
    list.add({"area.not_closed", Severity::error, "way/-2 is not closed", {"way/-2"}, "a.osm", 9, {}, {}, {}});
    list.add({"graph.isolated_area", Severity::warning, "isolated", {"way/-3"}, "a.osm", 12, {}, {}, {}});
    CHECK(list.size() == 3);
    CHECK(list.count(Severity::error) == 2);
    CHECK(list.count(Severity::warning) == 1);
    CHECK(list.count(Severity::info) == 0);
    CHECK(list.count("area.not_closed") == 2);
    CHECK(list.count("area") == 0);
    CHECK(list.has_errors());

    Diagnostics other;
    other.add({"x.y", Severity::info, "m", {}, "", 0, {}, {}, {}});
    list.append(other);
    CHECK(list.size() == 4);
    CHECK(list.items().back().code == "x.y");
}

TEST_CASE("Diagnostic values are looked up by name", "[core]") {
    Diagnostic d;
    d.values = {{"distance_m", 19.75}, {"area_m2", 3.5}};
    REQUIRE(d.value("distance_m"));
    CHECK(*d.value("distance_m") == 19.75);
    CHECK(*d.value("area_m2") == 3.5);
    CHECK_FALSE(d.value("length_m"));
}

TEST_CASE("Severity names are stable", "[core]") {
    CHECK(std::string(osmag::to_string(Severity::info)) == "info");
    CHECK(std::string(osmag::to_string(Severity::warning)) == "warning");
    CHECK(std::string(osmag::to_string(Severity::error)) == "error");
}
