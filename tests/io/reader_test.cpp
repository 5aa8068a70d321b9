// Reading OSM XML into the raw Document: elements, attributes, tags, comments, unknown
// elements, bounds, lines and the non-fatal diagnostics.
#include <catch2/catch.hpp>

#include <string>

#include "osmag/io/reader.hpp"

using namespace osmag;
using namespace osmag::io;

namespace {

const Diagnostic* find_code(const Diagnostics& diagnostics, const std::string& code) {
    for (const auto& d : diagnostics) {
        if (d.code == code) return &d;
    }
    return nullptr;
}

std::string osm(const std::string& body) {
    return "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='JOSM'>\n" + body + "</osm>\n";
}

}  // namespace

TEST_CASE("reader: nodes keep id, coordinates, every attribute in order and their line") {
    const auto result = read_string(osm("  <node id='-1' action='modify' visible='true' lat='31.5' lon='121.25' root='true' x='0' />\n"
                                        "  <node id='7' lat='-0.000001' lon='-180'>\n"
                                        "    <tag k='name' v='root' />\n"
                                        "  </node>\n"),
                                    "small.osm");
    const Document& doc = result.document;
    CHECK(result.diagnostics.empty());
    CHECK(doc.source_name == "small.osm");
    REQUIRE(doc.nodes.size() == 2);
    const Node& a = doc.nodes[0];
    CHECK(a.id == -1);
    CHECK(a.lat == 31.5);
    CHECK(a.lon == 121.25);
    CHECK(a.valid_coordinates);
    CHECK(a.line == 3);
    REQUIRE(a.attributes.size() == 7);
    const char* names[] = {"id", "action", "visible", "lat", "lon", "root", "x"};
    const char* values[] = {"-1", "modify", "true", "31.5", "121.25", "true", "0"};
    for (std::size_t i = 0; i < 7; ++i) {
        CHECK(a.attributes[i].name == names[i]);
        CHECK(a.attributes[i].value == values[i]);
    }
    CHECK(*a.attribute("root") == "true");
    CHECK(a.attribute("alt") == nullptr);
    const Node& b = doc.nodes[1];
    CHECK(b.id == 7);
    CHECK(b.lat == -0.000001);
    CHECK(b.lon == -180.0);
    CHECK(b.line == 4);
    REQUIRE(b.tags.size() == 1);
    CHECK(*b.tag("name") == "root");
    REQUIRE(doc.find_node(7) == &doc.nodes[1]);
    CHECK(doc.node_index(-1) == std::optional<std::size_t>(0));
    CHECK(doc.find_node(8) == nullptr);
    REQUIRE(doc.osm_attributes.size() == 2);
    CHECK(doc.osm_attributes[0].name == "version");
    CHECK(doc.osm_attributes[0].value == "0.6");
    CHECK(doc.osm_attributes[1].name == "generator");
    CHECK(doc.osm_attributes[1].value == "JOSM");
    CHECK(doc.xml_version == "1.0");
    CHECK(doc.encoding == "UTF-8");
}

TEST_CASE("reader: ways keep nd refs and tags in order, relations their members") {
    const auto result = read_string(osm("  <node id='-1' lat='1' lon='2' />\n"
                                        "  <node id='-2' lat='1' lon='3' />\n"
                                        "  <node id='-3' lat='2' lon='3' />\n"
                                        "  <way id='-10' action='modify'>\n"
                                        "    <nd ref='-1' />\n"
                                        "    <nd ref='-2' />\n"
                                        "    <nd ref='-3' />\n"
                                        "    <nd ref='-1' />\n"
                                        "    <tag k='osmAG:type' v='area' />\n"
                                        "    <tag k='name' v='E1-101 &amp; &lt;lab&gt; &apos;x&apos; &quot;y&quot; &#38;&#x26;' />\n"
                                        "  </way>\n"
                                        "  <relation id='5'>\n"
                                        "    <member type='way' ref='-10' role='outer' />\n"
                                        "    <member type='node' ref='-1' role='' />\n"
                                        "    <member type='relation' ref='99' />\n"
                                        "    <tag k='type' v='multipolygon' />\n"
                                        "  </relation>\n"));
    const Document& doc = result.document;
    CHECK(result.diagnostics.empty());
    REQUIRE(doc.ways.size() == 1);
    const Way& way = doc.ways[0];
    CHECK(way.id == -10);
    CHECK(way.line == 6);
    CHECK(way.nodes == std::vector<ElementId>{-1, -2, -3, -1});
    CHECK(way.closed());
    REQUIRE(way.tags.size() == 2);
    CHECK(way.tags[0].key == "osmAG:type");
    CHECK(way.tags[1].value == "E1-101 & <lab> 'x' \"y\" &&");
    REQUIRE(way.layout.size() == 6);
    CHECK(way.layout[0].kind == ChildSlot::Kind::nd);
    CHECK(way.layout[4].kind == ChildSlot::Kind::tag);
    CHECK(way.layout[5].index == 1);
    REQUIRE(doc.relations.size() == 1);
    const Relation& relation = doc.relations[0];
    CHECK(relation.line == 14);
    REQUIRE(relation.members.size() == 3);
    CHECK(relation.members[0].type == ElementType::way);
    CHECK(relation.members[0].ref == -10);
    CHECK(relation.members[0].role == "outer");
    CHECK(relation.members[1].type == ElementType::node);
    CHECK(relation.members[2].type == ElementType::relation);
    CHECK(relation.members[2].ref == 99);
    CHECK(relation.members[2].role.empty());
    CHECK(*relation.tag("type") == "multipolygon");
    CHECK(doc.find_relation(5) == &relation);
    CHECK(doc.find_way(-10) == &way);
    REQUIRE(doc.layout.size() == 5);
    CHECK(doc.layout[3].kind == Document::Slot::Kind::way);
    CHECK(doc.layout[4].kind == Document::Slot::Kind::relation);
}

TEST_CASE("reader: comments are kept in their place, at the top level and inside elements") {
    const auto result = read_string(osm("  <!-- out1 passage use \"out1\"-->\n"
                                        "  <node id='-1' lat='1' lon='2' />\n"
                                        "  <!-- <node id='-9' lat='1' lon='2' />\n"
                                        "       two lines -->\n"
                                        "  <node id='-2' lat='1' lon='3' />\n"
                                        "  <way id='-10'>\n"
                                        "    <nd ref='-1' /><!--mark s8-->\n"
                                        "    <nd ref='-2' />\n"
                                        "    <!-- <tag k='osmAG:parent' v='-125355' /> -->\n"
                                        "    <tag k='level' v='1' />\n"
                                        "  </way>\n"));
    const Document& doc = result.document;
    CHECK(result.diagnostics.empty());
    REQUIRE(doc.extras.size() == 2);
    CHECK(doc.extras[0].kind == Extra::Kind::comment);
    CHECK(doc.extras[0].text == " out1 passage use \"out1\"");
    CHECK(doc.extras[0].line == 3);
    CHECK(doc.extras[1].text == " <node id='-9' lat='1' lon='2' />\n       two lines ");
    CHECK(doc.extras[1].line == 5);  // where the comment starts
    REQUIRE(doc.nodes.size() == 2);  // the commented-out node is not a node
    REQUIRE(doc.layout.size() == 5);
    CHECK(doc.layout[0].kind == Document::Slot::Kind::extra);
    CHECK(doc.layout[1].kind == Document::Slot::Kind::node);
    CHECK(doc.layout[2].kind == Document::Slot::Kind::extra);
    CHECK(doc.layout[2].index == 1);
    const Way& way = doc.ways.at(0);
    CHECK(way.nodes.size() == 2);
    REQUIRE(way.extras.size() == 2);
    CHECK(way.extras[0].text == "mark s8");
    CHECK(way.extras[0].line == 9);
    CHECK(way.extras[1].text == " <tag k='osmAG:parent' v='-125355' /> ");
    CHECK(way.extras[1].line == 11);
    REQUIRE(way.layout.size() == 5);
    CHECK(way.layout[0].kind == ChildSlot::Kind::nd);
    CHECK(way.layout[1].kind == ChildSlot::Kind::extra);
    CHECK(way.layout[2].kind == ChildSlot::Kind::nd);
    CHECK(way.layout[3].kind == ChildSlot::Kind::extra);
    CHECK(way.layout[4].kind == ChildSlot::Kind::tag);
    CHECK(way.tags.size() == 1);
    // "<nd/><!--…-->" on one line: no text before the comment, which differs from JOSM's indentation.
    REQUIRE(doc.text(way.layout[1].text) != nullptr);
    CHECK(*doc.text(way.layout[1].text) == "");
    CHECK(way.layout[2].text == default_text);
}

TEST_CASE("reader: comments and processing instructions outside <osm> go to prolog and epilog") {
    const auto result = read_string("<?xml version='1.0'?>\n<!-- before -->\n<?app data?>\n<osm version='0.6'>\n</osm>\n<!-- after -->\n");
    const Document& doc = result.document;
    REQUIRE(doc.prolog.size() == 2);
    CHECK(doc.prolog[0].kind == Extra::Kind::comment);
    CHECK(doc.prolog[0].text == " before ");
    CHECK(doc.prolog[1].kind == Extra::Kind::element);
    CHECK(doc.prolog[1].text == "<?app data?>");
    REQUIRE(doc.epilog.size() == 1);
    CHECK(doc.epilog[0].text == " after ");
    CHECK(doc.nodes.empty());
}

TEST_CASE("reader: bounds is parsed and kept verbatim in its place") {
    const auto result = read_string(osm("  <bounds minlat='31.1' minlon='121.5' maxlat='31.2' maxlon='121.6' origin='osmium' />\n"
                                        "  <node id='1' lat='31.15' lon='121.55' />\n"));
    const Document& doc = result.document;
    CHECK(result.diagnostics.empty());
    REQUIRE(doc.bounds.has_value());
    CHECK(doc.bounds->minlat == 31.1);
    CHECK(doc.bounds->minlon == 121.5);
    CHECK(doc.bounds->maxlat == 31.2);
    CHECK(doc.bounds->maxlon == 121.6);
    REQUIRE(doc.extras.size() == 1);
    CHECK(doc.extras[0].kind == Extra::Kind::element);
    CHECK(doc.extras[0].text == "<bounds minlat='31.1' minlon='121.5' maxlat='31.2' maxlon='121.6' origin='osmium' />");
    CHECK(doc.extras[0].line == 3);
    CHECK(doc.layout.at(0).kind == Document::Slot::Kind::extra);

    const auto bad = read_string(osm("  <bounds minlat='x' minlon='121.5' maxlat='31.2' maxlon='121.6'/>\n"));
    CHECK_FALSE(bad.document.bounds.has_value());
    REQUIRE(bad.diagnostics.size() == 1);
    CHECK(bad.diagnostics.items()[0].code == "osm.bad_bounds");
    CHECK(bad.document.extras.size() == 1);
}

TEST_CASE("reader: unknown elements are kept verbatim with their content, and reported as info") {
    const auto result = read_string(osm("  <changeset id='3' open='false'>\n"
                                        "    <tag k='comment' v='a &amp; b' />\n"
                                        "    <!-- note -->\n"
                                        "    <discussion>text &lt; more</discussion>\n"
                                        "  </changeset>\n"
                                        "  <node id='1' lat='0' lon='0'>\n"
                                        "    <x:extension xmlns:x='urn:test' x:a='1'/>\n"
                                        "  </node>\n"));
    const Document& doc = result.document;
    REQUIRE(doc.extras.size() == 1);
    CHECK(doc.extras[0].text ==
          "<changeset id='3' open='false'>\n    <tag k='comment' v='a &amp; b' />\n    <!-- note -->\n"
          "    <discussion>text &lt; more</discussion>\n  </changeset>");
    CHECK(doc.extras[0].line == 3);
    REQUIRE(doc.nodes.size() == 1);
    REQUIRE(doc.nodes[0].extras.size() == 1);
    CHECK(doc.nodes[0].extras[0].text == "<x:extension xmlns:x='urn:test' x:a='1'/>");  // as written
    CHECK(doc.nodes[0].tags.empty());
    REQUIRE(result.diagnostics.count("osm.unknown_element") == 2);
    const auto& first = result.diagnostics.items()[0];
    CHECK(first.severity == Severity::info);
    CHECK(first.line == 3);
    CHECK(first.message.find("<changeset>") != std::string::npos);
    const auto& second = result.diagnostics.items()[1];
    CHECK(second.elements == std::vector<std::string>{"node/1"});
    CHECK(second.line == 9);
}

TEST_CASE("reader: bad coordinates keep the node, flagged, with one diagnostic each") {
    const auto result = read_string(osm("  <node id='-1' lat='91' lon='0' />\n"
                                        "  <node id='-2' lat='abc' lon='0' />\n"
                                        "  <node id='-3' lon='0' />\n"
                                        "  <node id='-4' lat='nan' lon='inf' />\n"
                                        "  <node id='-5' lat='0' lon='-180.5' />\n"
                                        "  <node id='-6' lat='1e999' lon='0' />\n"
                                        "  <node id='-7' lat='-90' lon='180' />\n"
                                        "  <node id='-8' lat=' 1' lon='0' />\n"));
    const Document& doc = result.document;
    REQUIRE(doc.nodes.size() == 8);
    CHECK(result.diagnostics.count("osm.bad_coordinate") == 7);
    CHECK(result.diagnostics.size() == 7);
    for (std::size_t i = 0; i < 8; ++i) CHECK(doc.nodes[i].valid_coordinates == (i == 6));
    const auto& items = result.diagnostics.items();
    CHECK(items[0].severity == Severity::error);
    CHECK(items[0].elements == std::vector<std::string>{"node/-1"});
    CHECK(items[0].line == 3);
    CHECK(items[0].file == "<string>");
    CHECK(items[0].message == "node -1 has lat='91', outside [-90, 90]; it has no usable position");
    CHECK(items[1].message == "node -2 has lat='abc', which is not a number; it has no usable position");
    CHECK(items[2].message == "node -3 has no lat attribute; it has no usable position");
    CHECK(items[3].message ==
          "node -4 has lat='nan', which is not a finite number and has lon='inf', which is not a finite number; "
          "it has no usable position");
    CHECK(items[4].message == "node -5 has lon='-180.5', outside [-180, 180]; it has no usable position");
    CHECK(items[5].message == "node -6 has lat='1e999', which is not a finite number; it has no usable position");
    CHECK(items[6].elements == std::vector<std::string>{"node/-8"});
}

TEST_CASE("reader: duplicate ids are a warning when identical, an error otherwise") {
    const auto result = read_string(osm("  <node id='-1' lat='1' lon='2' root='true'>\n"
                                        "    <tag k='name' v='root' />\n"
                                        "  </node>\n"
                                        "  <node id='-1' lat='1' lon='2' />\n"
                                        "  <node id='-2' lat='1' lon='3' />\n"
                                        "  <node id='-2' lat='1' lon='4' />\n"
                                        "  <way id='-1'><nd ref='-1' /><nd ref='-2' /></way>\n"
                                        "  <way id='-1'><nd ref='-1' /><nd ref='-2' /></way>\n"
                                        "  <way id='-3'><nd ref='-1' /><nd ref='-2' /></way>\n"
                                        "  <way id='-3'><nd ref='-2' /><nd ref='-1' /></way>\n"));
    const Document& doc = result.document;
    CHECK(doc.nodes.size() == 4);
    CHECK(doc.ways.size() == 4);
    CHECK(doc.find_node(-1) == &doc.nodes[0]);  // the first wins
    CHECK(doc.find_node(-2) == &doc.nodes[2]);
    CHECK(doc.find_way(-3) == &doc.ways[2]);
    REQUIRE(result.diagnostics.count("osm.duplicate_id") == 4);
    REQUIRE(result.diagnostics.size() == 4);
    const auto& items = result.diagnostics.items();
    CHECK(items[0].severity == Severity::warning);
    CHECK(items[0].elements == std::vector<std::string>{"node/-1"});
    CHECK(items[0].line == 6);
    CHECK(items[0].message == "node -1 appears twice (lines 3 and 6) with the same coordinates; the first one is used");
    CHECK(items[1].severity == Severity::error);
    CHECK(items[1].message == "node -2 appears twice (lines 7 and 8) with different coordinates; the first one is used");
    CHECK(items[2].severity == Severity::warning);
    CHECK(items[2].elements == std::vector<std::string>{"way/-1"});
    CHECK(items[3].severity == Severity::error);
    CHECK(items[3].elements == std::vector<std::string>{"way/-3"});
    CHECK(items[3].message.find("lines 11 and 12") != std::string::npos);
}

TEST_CASE("reader: a way naming a node that is not in the file, or with fewer than 2 nodes, is an error") {
    const auto result = read_string(osm("  <node id='-1' lat='1' lon='2' />\n"
                                        "  <way id='-10'>\n"
                                        "    <nd ref='-1' />\n"
                                        "    <nd ref='-77' />\n"
                                        "    <nd ref='-1' />\n"
                                        "    <nd ref='-77' />\n"
                                        "  </way>\n"
                                        "  <way id='-11'>\n"
                                        "    <nd ref='-1' />\n"
                                        "  </way>\n"
                                        "  <way id='-12' />\n"));
    REQUIRE(result.diagnostics.size() == 3);
    const auto& items = result.diagnostics.items();
    const Diagnostic* missing = find_code(result.diagnostics, "osm.missing_node");
    REQUIRE(missing != nullptr);
    CHECK(result.diagnostics.count("osm.missing_node") == 1);  // once per way and node
    CHECK(missing->severity == Severity::error);
    CHECK(missing->elements == std::vector<std::string>{"way/-10", "node/-77"});
    CHECK(missing->line == 4);
    CHECK(missing->message == "way -10 refers to node -77, which is not in the file");
    CHECK(result.diagnostics.count("osm.way_too_short") == 2);
    CHECK(items[1].code == "osm.way_too_short");
    CHECK(items[1].elements == std::vector<std::string>{"way/-11"});
    CHECK(items[1].line == 10);
    CHECK(items[1].message == "way -11 has 1 node; a way needs at least 2");
    CHECK(items[2].message == "way -12 has 0 nodes; a way needs at least 2");
    CHECK(result.document.ways.size() == 3);
}

TEST_CASE("reader: elements with a non-numeric id are left out of the map but kept verbatim") {
    const auto result = read_string(osm("  <node id='abc' lat='1' lon='2'><tag k='a' v='b'/></node>\n"
                                        "  <node lat='1' lon='2' />\n"
                                        "  <node id='1' lat='1' lon='2' />\n"
                                        "  <node id='2' lat='1' lon='3' />\n"
                                        "  <way id='w1'><nd ref='1' /></way>\n"
                                        "  <way id='3'><nd ref='1' /><nd ref='x' /><nd ref='2' /></way>\n"
                                        "  <relation id='4'><member type='area' ref='1' role='' /><member type='way' ref='' /></relation>\n"));
    const Document& doc = result.document;
    CHECK(doc.nodes.size() == 2);
    CHECK(doc.ways.size() == 1);
    REQUIRE(doc.extras.size() == 3);
    CHECK(doc.extras[0].text == "<node id='abc' lat='1' lon='2'><tag k='a' v='b'/></node>");
    CHECK(doc.extras[0].line == 3);
    CHECK(doc.extras[1].text == "<node lat='1' lon='2' />");
    CHECK(doc.extras[2].text == "<way id='w1'><nd ref='1' /></way>");
    const Way& way = doc.ways[0];
    CHECK(way.nodes == std::vector<ElementId>{1, 2});
    REQUIRE(way.extras.size() == 1);
    CHECK(way.extras[0].text == "<nd ref='x' />");
    CHECK(doc.relations.at(0).members.empty());
    CHECK(doc.relations.at(0).extras.size() == 2);
    CHECK(result.diagnostics.count("osm.bad_id") == 5);
    CHECK(result.diagnostics.count("osm.bad_member") == 1);
    CHECK(result.diagnostics.size() == 6);
    const auto& items = result.diagnostics.items();
    CHECK(items[0].severity == Severity::error);
    CHECK(items[0].line == 3);
    CHECK(items[0].message == "node has id='abc', which is not an integer; it is not part of the map (and is written back unchanged)");
    CHECK(items[1].message == "node has no id attribute; it is not part of the map (and is written back unchanged)");
    CHECK(items[3].elements == std::vector<std::string>{"way/3"});
    CHECK(items[3].message ==
          "way/3 has an <nd> with ref='x', which is not an integer; it is left out of the way (and written back unchanged)");
    CHECK(items[4].code == "osm.bad_member");
    CHECK(items[4].elements == std::vector<std::string>{"relation/4"});
}

TEST_CASE("reader: odd content inside tags is dropped with a warning, never silently") {
    const auto result = read_string(osm("  <node id='1' lat='1' lon='2'>\n"
                                        "    <tag k='a' v='b'>text<x/><!--c--></tag>\n"
                                        "    <tag k='only' />\n"
                                        "    <tag k='c' v='d' extra='e' />\n"
                                        "  </node>\n"));
    const Node& node = result.document.nodes.at(0);
    REQUIRE(node.tags.size() == 2);
    CHECK(node.tags[0].key == "a");
    CHECK(node.tags[1].key == "c");
    REQUIRE(node.extras.size() == 1);
    CHECK(node.extras[0].text == "<tag k='only' />");
    CHECK(result.diagnostics.count("osm.unexpected_content") == 3);
    CHECK(result.diagnostics.count("osm.bad_tag") == 1);
    CHECK(result.diagnostics.count("osm.dropped_attribute") == 1);
    CHECK(result.diagnostics.size() == 5);
}

TEST_CASE("reader: an osm root with namespaces and extra attributes keeps them, deleted() reads action") {
    const auto result = read_string("<osm xmlns:x='urn:x' version='0.6' upload='never'>\n"
                                    "  <node id='1' action='delete' lat='1' lon='2' />\n"
                                    "  <node id='2' lat='1' lon='2' />\n</osm>");
    const auto& attributes = result.document.osm_attributes;
    REQUIRE(attributes.size() == 3);
    CHECK(attributes[0].name == "xmlns:x");
    CHECK(attributes[0].value == "urn:x");
    CHECK(attributes[2].name == "upload");
    CHECK(result.document.nodes[0].deleted());
    CHECK_FALSE(result.document.nodes[1].deleted());
}

TEST_CASE("reader: element helpers set, replace and remove tags, keeping the layout consistent") {
    auto result = read_string(osm("  <way id='1'>\n    <tag k='a' v='1' />\n    <!-- c -->\n    <tag k='b' v='2' />\n"
                                  "    <tag k='c' v='3' />\n  </way>\n"));
    Way& way = result.document.ways.at(0);
    way.set_tag("b", "20");
    way.set_tag("d", "4");
    CHECK(*way.tag("b") == "20");
    CHECK(way.tags.size() == 4);
    CHECK(way.remove_tag("a"));
    CHECK_FALSE(way.remove_tag("zzz"));
    REQUIRE(way.tags.size() == 3);
    CHECK(way.tags[0].key == "b");
    REQUIRE(way.layout.size() == 3);
    CHECK(way.layout[0].kind == ChildSlot::Kind::extra);
    CHECK(way.layout[1].kind == ChildSlot::Kind::tag);
    CHECK(way.layout[1].index == 0);
    CHECK(way.layout[2].index == 1);
}

TEST_CASE("reader: element references print as OSM does") {
    CHECK(ElementRef{ElementType::way, -179257}.str() == "way/-179257");
    CHECK(ElementRef{ElementType::node, 5}.str() == "node/5");
    CHECK(ElementRef{ElementType::relation, 0}.str() == "relation/0");
    CHECK(ElementRef{ElementType::way, 1} == ElementRef{ElementType::way, 1});
    CHECK_FALSE(ElementRef{ElementType::way, 1} == ElementRef{ElementType::node, 1});
    CHECK(std::string(to_string(ElementType::relation)) == "relation");
}

TEST_CASE("reader: a document larger than one 64 KiB chunk reads whole") {
    std::string body;
    for (int i = 1; i <= 3000; ++i) {
        body += "  <node id='-" + std::to_string(i) + "' action='modify' visible='true' lat='31." + std::to_string(i) +
                "' lon='121." + std::to_string(i) + "' />\n";
    }
    const std::string xml = osm(body);
    REQUIRE(xml.size() > 3 * 64 * 1024);
    const auto result = read_string(xml);
    REQUIRE(result.document.nodes.size() == 3000);
    CHECK(result.document.nodes[2999].id == -3000);
    CHECK(result.document.nodes[2999].line == 3002);
    CHECK(result.document.nodes[2999].lon == 121.3);
    CHECK(result.diagnostics.empty());
}
