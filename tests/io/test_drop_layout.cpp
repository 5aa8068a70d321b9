// Document::drop_source_layout: what a graph and a planner read stays (ids, tags,
// coordinates, nd refs, members); what only the lossless writer needs goes; the document
// still writes a file that reads back as the same elements.
#include <catch2/catch.hpp>

#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"

using namespace osmag;

TEST_CASE("drop_source_layout keeps what is read and frees what only the writer needs", "[io][layout]") {
    const char* xml = R"(<?xml version='1.0' encoding='UTF-8'?>
<osm version='0.6' generator='JOSM'>
  <!-- a comment -->
  <node id='-1' lat='31.0'   lon='121.0' version='3'><tag k='name' v='root' /></node>
  <node id='-2' lat='31.00001' lon='121.00002' action='modify' />
  <way id='-3'>
    <tag k='highway' v='footway' />
    <nd ref='-1' /><!-- inside --><nd ref='-2' />
  </way>
  <relation id='-4'><member type='way' ref='-3' role='outer' /><tag k='type' v='route' /></relation>
</osm>
)";
    auto read = io::read_string(xml, "t.osm");
    auto& d = read.document;
    REQUIRE_FALSE(d.nodes.front().attributes.empty());
    d.drop_source_layout();
    CHECK(d.nodes.front().attributes.empty());
    CHECK(d.ways.front().layout.empty());
    CHECK(d.ways.front().extras.empty());
    CHECK(d.layout.empty());
    CHECK(d.texts.empty());
    // What the model reads.
    CHECK(d.nodes[1].lat == 31.00001);
    CHECK(d.nodes[1].lon == 121.00002);
    CHECK(*d.nodes[0].tag("name") == "root");
    CHECK(d.ways[0].nodes == std::vector<io::ElementId>{-1, -2});
    CHECK(*d.ways[0].tag("highway") == "footway");
    REQUIRE(d.relations[0].members.size() == 1);
    CHECK(d.relations[0].members[0].role == "outer");
    // Written, it reads back as the same elements, in JOSM's layout.
    const auto again = io::read_string(io::write_string(d), "again.osm").document;
    REQUIRE(again.nodes.size() == 2);
    CHECK(again.nodes[1].lat == 31.00001);
    CHECK(again.nodes[0].id == -1);
    CHECK(*again.nodes[0].tag("name") == "root");
    CHECK(again.ways[0].nodes == d.ways[0].nodes);
    CHECK(again.relations[0].members[0].ref == -3);
    CHECK_FALSE(again.nodes[0].attribute("version"));
}
