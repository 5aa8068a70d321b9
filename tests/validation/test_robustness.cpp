// Degenerate input never crashes the validator: every problem becomes a diagnostic.
#include <catch2/catch.hpp>

#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/validation/report.hpp"
#include "osmag/validation/validator.hpp"

namespace {

osmag::Diagnostics validate_xml(const std::string& body) {
    const std::string xml = "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6'>\n"
                            "<node id='-1' lat='31.0' lon='121.0'><tag k='name' v='root'/></node>\n"
                            "<node id='-2' lat='31.0001' lon='121.0'/>\n"
                            "<node id='-3' lat='31.0001' lon='121.0001'/>\n"
                            "<node id='-4' lat='31.0' lon='121.0001'/>\n"
                            "<node id='-5' lat='31.00005' lon='121.00005'/>\n" +
                            body + "</osm>\n";
    auto read = osmag::io::read_string(xml, "robust.osm");
    osmag::Diagnostics load = read.diagnostics;
    const auto graph = osmag::model::AreaGraph::build(read.document, load);
    auto diagnostics = osmag::validation::validate(graph, load);
    // Both serialisers cope with whatever came out.
    CHECK_FALSE(osmag::validation::to_json(diagnostics).empty());
    CHECK_FALSE(osmag::validation::to_geojson(diagnostics, graph.frame()).empty());
    return diagnostics;
}

const char* area_tags = "<tag k='osmAG:type' v='area'/><tag k='osmAG:areaType' v='room'/><tag k='level' v='1'/>";

}  // namespace

TEST_CASE("areas and passages without usable nodes", "[validation][robustness]") {
    const auto d = validate_xml(std::string("<way id='-10'>") + area_tags + "</way>\n" +
                                "<way id='-11'><nd ref='-2'/>" + area_tags + "</way>\n" +
                                "<way id='-12'><nd ref='-77'/><nd ref='-78'/><nd ref='-79'/><nd ref='-77'/>" + area_tags +
                                "</way>\n"
                                "<way id='-13'><tag k='osmAG:type' v='passage'/><tag k='osmAG:from' v='-10'/>"
                                "<tag k='osmAG:to' v='-12'/></way>\n");
    CHECK(d.count("area.too_few_vertices") == 3);
    CHECK(d.count("passage.too_few_nodes") == 1);
    CHECK(d.count("osm.missing_node") == 3);
}

TEST_CASE("children of a self-intersecting parent and a spiky child", "[validation][robustness]") {
    // Parent: a bow tie; child: a square with a spike out to node -5 and back.
    const auto d = validate_xml(
        "<way id='-10'><nd ref='-1'/><nd ref='-3'/><nd ref='-2'/><nd ref='-4'/><nd ref='-1'/>"
        "<tag k='osmAG:type' v='area'/><tag k='osmAG:areaType' v='structure'/><tag k='level' v='1'/></way>\n"
        "<way id='-11'><nd ref='-1'/><nd ref='-2'/><nd ref='-5'/><nd ref='-2'/><nd ref='-3'/><nd ref='-4'/><nd ref='-1'/>" +
        std::string(area_tags) + "<tag k='osmAG:parent' v='-10'/></way>\n");
    CHECK(d.count("area.self_intersection") == 1);
    CHECK(d.count("area.spike") == 1);
    // Vertex tests still run (even-odd rule) but no area is measured for non-simple polygons.
    for (const auto& x : d)
        if (x.code == "hierarchy.child_outside_parent") CHECK_FALSE(x.value("area_m2"));
}

TEST_CASE("passages to themselves, to nothing, and to areas on no level", "[validation][robustness]") {
    const auto d = validate_xml(
        "<way id='-10'><nd ref='-1'/><nd ref='-2'/><nd ref='-3'/><nd ref='-4'/><nd ref='-1'/>"
        "<tag k='osmAG:type' v='area'/><tag k='osmAG:areaType' v='room'/></way>\n"
        "<way id='-11'><nd ref='-1'/><nd ref='-2'/><tag k='osmAG:type' v='passage'/>"
        "<tag k='osmAG:from' v='-10'/><tag k='osmAG:to' v='-10'/><tag k='level' v='x;y'/></way>\n"
        "<way id='-12'><nd ref='-1'/><nd ref='-5'/><tag k='osmAG:type' v='passage'/>"
        "<tag k='osmAG:from' v='-10'/><tag k='osmAG:to' v='gone'/></way>\n");
    CHECK(d.count("passage.same_area") == 1);
    CHECK(d.count("reference.dangling") == 1);
    CHECK(d.count("level.unparseable") == 1);
    CHECK(d.count("passage.node_off_boundary") == 1);  // node -5 is inside -10
}
