// Writing a Document as JOSM-style OSM XML, edits winning over stale text, the layout of
// added children, escaping, fresh ids, and the atomic file replacement.
#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>
#include <filesystem>
#include <sstream>
#include <string>

#include "osmag/io/atomic_file.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/io/xml_text.hpp"
#include "support/support.hpp"

using namespace osmag::io;
namespace fs = std::filesystem;

namespace {

Node make_node(ElementId id, double lat, double lon) {
    Node node;
    node.id = id;
    node.lat = lat;
    node.lon = lon;
    return node;
}

std::vector<std::string> folder_entries(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

const std::string josm_header = "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='JOSM'>\n";

}  // namespace

TEST_CASE("writer: a new document is written in JOSM's layout") {
    Document doc;
    doc.add_node(make_node(-1, 31.5, 121.25));
    Node tagged = make_node(-2, 31.5, 121.26);
    tagged.set_tag("name", "a&b <> '\"");
    doc.add_node(tagged);
    Way way;
    way.id = -3;
    way.nodes = {-1, -2};
    way.set_tag("osmAG:type", "passage");
    doc.add_way(way);
    Relation relation;
    relation.id = -4;
    relation.members.push_back({ElementType::way, -3, "outer"});
    relation.set_tag("type", "multipolygon");
    doc.add_relation(relation);
    doc.extras.push_back({Extra::Kind::comment, "note", 0});
    const std::string expected = josm_header +
                                 "  <node id='-1' lat='31.5' lon='121.25' />\n"
                                 "  <node id='-2' lat='31.5' lon='121.26'>\n"
                                 "    <tag k='name' v='a&amp;b &lt;&gt; &apos;&quot;' />\n"
                                 "  </node>\n"
                                 "  <way id='-3'>\n"
                                 "    <nd ref='-1' />\n"
                                 "    <nd ref='-2' />\n"
                                 "    <tag k='osmAG:type' v='passage' />\n"
                                 "  </way>\n"
                                 "  <relation id='-4'>\n"
                                 "    <member type='way' ref='-3' role='outer' />\n"
                                 "    <tag k='type' v='multipolygon' />\n"
                                 "  </relation>\n"
                                 "  <!--note-->\n"
                                 "</osm>\n";
    CHECK(write_string(doc) == expected);
    std::ostringstream stream;
    write_stream(doc, stream);
    CHECK(stream.str() == expected);
    CHECK(write_string(Document{}) == josm_header + "</osm>\n");

    // What it wrote reads back to the same content.
    const auto back = read_string(expected);
    CHECK(back.diagnostics.empty());
    CHECK(*back.document.nodes[1].tag("name") == "a&b <> '\"");
    CHECK(write_string(back.document) == expected);
}

TEST_CASE("writer: numbers use the shortest text that reads back exactly, without exponent") {
    Document doc;
    doc.add_node(make_node(-9223372036854775807, 0.1 + 0.2, 1e-7));
    doc.add_node(make_node(12, -90, 180));
    doc.add_node(make_node(13, 31.17947960453, 121.59139728492));
    const std::string out = write_string(doc);
    CHECK(out.find("<node id='-9223372036854775807' lat='0.30000000000000004' lon='0.0000001' />") != std::string::npos);
    CHECK(out.find("<node id='12' lat='-90' lon='180' />") != std::string::npos);
    CHECK(out.find("<node id='13' lat='31.17947960453' lon='121.59139728492' />") != std::string::npos);
    const auto back = read_string(out);
    CHECK(back.document.nodes[0].lat == 0.1 + 0.2);
    CHECK(back.document.nodes[0].lon == 1e-7);
}

TEST_CASE("writer: tabs, newlines and carriage returns survive as numeric references, other controls are refused") {
    Document doc;
    Node node = make_node(1, 0, 0);
    node.set_tag("note", "a\tb\nc\rd");
    doc.add_node(node);
    const std::string out = write_string(doc);
    CHECK(out.find("v='a&#x9;b&#xA;c&#xD;d'") != std::string::npos);
    CHECK(*read_string(out).document.nodes[0].tag("note") == "a\tb\nc\rd");

    doc.nodes[0].set_tag("note", std::string("bell\x07", 5));
    CHECK_THROWS_WITH(write_string(doc), "cannot write attribute v of node/1 as XML: it is not valid UTF-8 or holds a "
                                         "control character that XML 1.0 cannot represent");
    doc.nodes[0].set_tag("note", "\xff");
    CHECK_THROWS_AS(write_string(doc), WriteError);
    doc.nodes[0].set_tag("note", "上海科技大学 ok");
    CHECK_NOTHROW(write_string(doc));
    doc.extras.push_back({Extra::Kind::comment, "a -- b", 0});
    CHECK_THROWS_WITH(write_string(doc), "cannot write the comment at the top level as XML: it holds \"--\", ends "
                                         "with '-', or is not valid text");
}

TEST_CASE("writer: xml_text escapes as JOSM does and checks UTF-8") {
    std::string out;
    CHECK(append_escaped_attribute(out, "<&>'\"\t\n\r é"));
    CHECK(out == "&lt;&amp;&gt;&apos;&quot;&#x9;&#xA;&#xD; é");
    out.clear();
    CHECK(append_escaped_text(out, "<&>'\"\t\n\r]]>"));
    CHECK(out == "&lt;&amp;>'\"\t\n&#xD;]]&gt;");
    out.clear();
    CHECK_FALSE(append_escaped_text(out, "\xc0\xaf"));         // overlong
    CHECK_FALSE(append_escaped_text(out, "\xed\xa0\x80"));     // surrogate
    CHECK_FALSE(append_escaped_text(out, "\xef\xbf\xbf"));     // U+FFFF
    CHECK_FALSE(append_escaped_text(out, "\xe4\xb8"));         // cut sequence
    CHECK(append_escaped_text(out, "\xf0\x9f\x98\x80"));       // U+1F600
    CHECK(valid_comment_text(" <tag k='a' v='b' /> "));
    CHECK_FALSE(valid_comment_text("a--b"));
    CHECK_FALSE(valid_comment_text("ends-"));
}

TEST_CASE("writer: the original text of id, lat and lon is kept only while it still says the same") {
    const std::string xml = josm_header +
                            "  <node id='-01' action='modify' lat='31.10' lon='+121.5x' />\n"
                            "  <node id='-2' action='modify' visible='true' lat='31.100' lon='121.500' />\n"
                            "  <way id='-3' action='modify'>\n    <nd ref='-01' />\n    <nd ref='-2' />\n  </way>\n"
                            "</osm>\n";
    auto result = read_string(xml);
    Document& doc = result.document;
    REQUIRE(doc.nodes.size() == 2);
    CHECK_FALSE(doc.nodes[0].valid_coordinates);  // lon is not a number
    // Unchanged: every text as it was (the invalid lon too, rather than a made-up 0).
    const std::string same = write_string(doc);
    CHECK(same.find("<node id='-01' action='modify' lat='31.10' lon='+121.5x' />") != std::string::npos);
    CHECK(same.find("lat='31.100' lon='121.500'") != std::string::npos);
    CHECK(same == xml);  // nd ref='-01' too: unusual start tags are kept as written

    doc.nodes[1].lat = 31.25;
    doc.nodes[1].id = -7;
    doc.ways[0].nodes[1] = -7;
    const std::string edited = write_string(doc);
    CHECK(edited.find("<node id='-7' action='modify' visible='true' lat='31.25' lon='121.500' />") != std::string::npos);
    CHECK(edited.find("<nd ref='-7' />") != std::string::npos);
    CHECK(edited.find("<nd ref='-01' />") != std::string::npos);
    doc.ways[0].nodes[0] = -2;
    CHECK(write_string(doc).find("<nd ref='-2' />\n    <nd ref='-7' />") != std::string::npos);
    doc.ways[0].nodes[0] = -1;  // back to the value read: the text as read again
    CHECK(write_string(doc).find("<nd ref='-01' />") != std::string::npos);

    // Fixing an invalid node: once valid, the numbers are written.
    doc.nodes[0].lon = 121.5;
    doc.nodes[0].valid_coordinates = true;
    CHECK(write_string(doc).find("<node id='-01' action='modify' lat='31.10' lon='121.5' />") != std::string::npos);

    // A node read without lat/lon that is given a position gets the attributes appended.
    auto missing = read_string(josm_header + "  <node id='5' visible='true' />\n</osm>\n");
    Node& node = missing.document.nodes.at(0);
    CHECK_FALSE(node.valid_coordinates);
    CHECK(write_string(missing.document).find("<node id='5' visible='true' />") != std::string::npos);
    node.lat = 1.5;
    node.lon = 2.5;
    node.valid_coordinates = true;
    CHECK(write_string(missing.document).find("<node id='5' visible='true' lat='1.5' lon='2.5' />") != std::string::npos);
}

TEST_CASE("writer: a document read is written back byte for byte, blank lines and comments included") {
    const std::string xml = josm_header +
                            "  <!-- head -->\n"
                            "  <node id='-1' action='modify' visible='true' lat='1' lon='2' />\n"
                            "\n"
                            "  <node id='-2' lat='1' lon='3'>\n"
                            "    <tag k='name' v='root' />\n"
                            "  </node>\n"
                            "    <way id='-3'>\n"
                            "    <nd ref='-1' /><!--mark s8-->\n"
                            "    <nd ref='-2' />\n"
                            "    <!-- <tag k='osmAG:parent' v='-125355' /> -->\n"
                            "    <tag k='level' v='1' />\n"
                            "  \n"
                            "  </way>\n"
                            "  <bounds minlat='1' minlon='2' maxlat='3' maxlon='4' />\n"
                            "  <relation id='-4'>\n"
                            "    <member type='way' ref='-3' role='' />\n"
                            "  </relation>\n"
                            "\n"
                            "</osm>\n";
    const auto result = read_string(xml);
    CHECK(result.diagnostics.empty());
    CHECK(write_string(result.document) == xml);
}

TEST_CASE("writer: added children go after the last of their kind, new elements after the last of theirs") {
    const std::string xml = josm_header +
                            "  <node id='-1' lat='1' lon='2' />\n"
                            "  <node id='-2' lat='1' lon='3' />\n"
                            "  <way id='-3'>\n"
                            "    <nd ref='-1' />\n"
                            "    <nd ref='-2' />\n"
                            "    <tag k='a' v='1' />\n"
                            "    <!-- trailing -->\n"
                            "  </way>\n"
                            "  <!-- end -->\n"
                            "</osm>\n";
    auto result = read_string(xml);
    Document& doc = result.document;
    const ElementId id = doc.fresh_id();
    CHECK(id == -4);
    doc.add_node(make_node(id, 2, 3));
    Way& way = doc.ways[0];
    way.nodes.push_back(id);
    way.set_tag("b", "2");
    Way added;
    added.id = doc.fresh_id();
    added.nodes = {-1, id};
    doc.add_way(added);
    CHECK(write_string(doc) == josm_header +
                                   "  <node id='-1' lat='1' lon='2' />\n"
                                   "  <node id='-2' lat='1' lon='3' />\n"
                                   "  <node id='-4' lat='2' lon='3' />\n"
                                   "  <way id='-3'>\n"
                                   "    <nd ref='-1' />\n"
                                   "    <nd ref='-2' />\n"
                                   "    <nd ref='-4' />\n"
                                   "    <tag k='a' v='1' />\n"
                                   "    <tag k='b' v='2' />\n"
                                   "    <!-- trailing -->\n"
                                   "  </way>\n"
                                   "  <way id='-5'>\n"
                                   "    <nd ref='-1' />\n"
                                   "    <nd ref='-4' />\n"
                                   "  </way>\n"
                                   "  <!-- end -->\n"
                                   "</osm>\n");
    // Removing children: their slots (and the text before them) go too.
    way.nodes.resize(1);
    CHECK(way.remove_tag("a"));
    const std::string removed = write_string(doc);
    CHECK(removed.find("  <way id='-3'>\n    <nd ref='-1' />\n    <tag k='b' v='2' />\n    <!-- trailing -->\n  </way>\n") !=
          std::string::npos);
    // A node that loses its only tag is written as an empty element again.
    auto tagged = read_string(josm_header + "  <node id='1' lat='0' lon='0'>\n    <tag k='a' v='b' />\n  </node>\n</osm>\n");
    tagged.document.nodes[0].remove_tag("a");
    CHECK(write_string(tagged.document) == josm_header + "  <node id='1' lat='0' lon='0' />\n</osm>\n");
}

TEST_CASE("writer: fresh ids are negative, below every id of any type, and new on each call") {
    Document empty;
    CHECK(empty.fresh_id() == -1);
    CHECK(empty.fresh_id() == -2);

    Document doc;
    doc.add_node(make_node(-5, 0, 0));
    doc.add_node(make_node(3, 0, 0));
    Way way;
    way.id = -10;
    doc.add_way(way);
    Relation relation;
    relation.id = -7;
    doc.add_relation(relation);
    CHECK(doc.fresh_id() == -11);
    CHECK(doc.fresh_id() == -12);
    doc.add_node(make_node(-20, 0, 0));  // added after the first call: still below it
    CHECK(doc.fresh_id() == -21);
    Relation low;
    low.id = -30;
    doc.relations.push_back(low);  // added directly: reindex() makes it known
    doc.reindex();
    CHECK(doc.fresh_id() == -31);
    CHECK(doc.find_relation(-30) == &doc.relations.back());
}

TEST_CASE("atomic write: a new file, no temporary left, and never over an existing file without overwrite") {
    const std::string dir = osmag::test::temp_dir();
    const std::string path = dir + "/map.osm";
    Document doc;
    doc.add_node(make_node(-1, 1, 2));
    write_file(doc, path);
    CHECK(osmag::test::read_text(path) == write_string(doc));
    CHECK(folder_entries(dir) == std::vector<std::string>{"map.osm"});
    struct stat info;
    REQUIRE(::stat(path.c_str(), &info) == 0);
    const mode_t mask = ::umask(0);
    ::umask(mask);
    CHECK((info.st_mode & 0777) == (0666 & ~mask));

    doc.nodes[0].lat = 5;
    CHECK_THROWS_WITH(write_file(doc, path), path + " exists; use -O/--overwrite to replace it");
    CHECK(osmag::test::read_text(path).find("lat='1'") != std::string::npos);
    CHECK(folder_entries(dir) == std::vector<std::string>{"map.osm"});

    // With overwrite: replaced, keeping the file's permissions.
    REQUIRE(::chmod(path.c_str(), 0640) == 0);
    write_file(doc, path, {true});
    CHECK(osmag::test::read_text(path).find("lat='5'") != std::string::npos);
    REQUIRE(::stat(path.c_str(), &info) == 0);
    CHECK((info.st_mode & 0777) == 0640);
    CHECK(folder_entries(dir) == std::vector<std::string>{"map.osm"});

    write_text_file_atomically("{}\n", dir + "/out.json");
    CHECK(osmag::test::read_text(dir + "/out.json") == "{}\n");
    CHECK_THROWS_WITH(write_text_file_atomically("[]", dir + "/out.json"),
                      dir + "/out.json exists; use -O/--overwrite to replace it");
}

TEST_CASE("atomic write: failures leave the existing file untouched and no temporary file behind") {
    const std::string dir = osmag::test::temp_dir();
    const std::string path = dir + "/map.osm";
    const std::string original = "original content\n";
    osmag::test::write_text(path, original);
    Document doc;
    doc.add_node(make_node(-1, 1, 2));

    SECTION("the folder does not exist") {
        CHECK_THROWS_AS(write_file(doc, dir + "/no/such/folder/map.osm"), WriteError);
        CHECK_FALSE(fs::exists(dir + "/no"));
    }
    SECTION("the parent is a regular file") {
        try {
            write_file(doc, path + "/inner.osm", {true});
            FAIL("wrote below a regular file");
        } catch (const WriteError& e) {
            CHECK(std::string(e.what()).find("cannot write " + path + "/inner.osm: cannot create a file in " + path) == 0);
        }
    }
    SECTION("the document cannot be written as XML") {
        doc.nodes[0].set_tag("bad", std::string("\x01", 1));
        CHECK_THROWS_AS(write_file(doc, path, {true}), WriteError);
    }
    SECTION("the target is a folder") {
        fs::create_directory(dir + "/folder.osm");
        CHECK_THROWS_WITH(write_file(doc, dir + "/folder.osm", {true}), "cannot write " + dir + "/folder.osm: it is a folder");
        CHECK(fs::is_directory(dir + "/folder.osm"));
        fs::remove(dir + "/folder.osm");
    }
    SECTION("the disk fills up while writing (file size limit)") {
        for (int i = 0; i < 2000; ++i) doc.add_node(make_node(-2 - i, 1, 2));
        REQUIRE(write_string(doc).size() > 40000);
        struct rlimit saved;
        REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved) == 0);
        const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);
        struct rlimit limited = saved;
        limited.rlim_cur = 16384;
        REQUIRE(::setrlimit(RLIMIT_FSIZE, &limited) == 0);
        std::string message;
        try {
            write_file(doc, path, {true});
        } catch (const WriteError& e) {
            message = e.what();
        }
        ::setrlimit(RLIMIT_FSIZE, &saved);
        std::signal(SIGXFSZ, previous_handler);
        CHECK(message == "cannot write " + path + ": File too large");
    }
    CHECK(osmag::test::read_text(path) == original);
    CHECK(folder_entries(dir) == std::vector<std::string>{"map.osm"});
}

TEST_CASE("writer: hand-edited start tags are written as they were until the element changes") {
    const std::string xml = josm_header +
                            "  <node id='-1' lat='1' lon='2' >\n"
                            "      <tag k='name' v='s3'/>\n"
                            "    <tag k=\"quoted\" v=\"say 'hi'\" />\n"
                            "    <tag v='reversed' k='order' />\n"
                            "    <tag k='entity' v='a &amp; &quot;b&quot;' />\n"
                            "    <tag k='literal' v='a \"b\" > c' />\n"
                            "  </node>\n"
                            "  <node\n      id='-2'   lat='1'\tlon='3'/>\n"
                            "  <node id='-3' lat='1.0' lon='3.50' />\n"
                            "  <way id='-4'>\n    <nd ref='-1'/>\n    <nd  ref='-2' />\n    <nd ref='-3' />\n  </way>\n"
                            "</osm>\n";
    auto result = read_string(xml);
    Document& doc = result.document;
    CHECK(result.diagnostics.empty());
    // Unusual: node -1, tags s3 / quoted / reversed / literal, node -2, two nd; not the
    // entity tag (the writer writes the same) nor node -3 (its text is kept anyway).
    CHECK(doc.raw_tags.size() == 8);
    CHECK(doc.nodes[0].raw_start_tag != no_raw_tag);
    CHECK(doc.nodes[2].raw_start_tag == no_raw_tag);
    CHECK(doc.raw_tags[doc.nodes[0].raw_start_tag - 1].text == "<node id='-1' lat='1' lon='2' ");
    CHECK(write_string(doc) == xml);

    doc.nodes[0].lat = 1.5;
    doc.nodes[0].set_tag("name", "s4");
    doc.nodes[0].set_tag("quoted", "say 'ho'");
    doc.nodes[1].set_tag("new", "yes");
    doc.ways[0].nodes[1] = -3;
    const std::string edited = write_string(doc);
    CHECK(edited.find("  <node id='-1' lat='1.5' lon='2'>\n      <tag k='name' v='s4' />\n"
                      "    <tag k='quoted' v='say &apos;ho&apos;' />\n    <tag v='reversed' k='order' />\n") !=
          std::string::npos);
    CHECK(edited.find("  <node\n      id='-2'   lat='1'\tlon='3'>\n    <tag k='new' v='yes' />\n  </node>\n") !=
          std::string::npos);
    CHECK(edited.find("    <nd ref='-1'/>\n    <nd ref='-3' />\n    <nd ref='-3' />\n") != std::string::npos);
    const auto back = read_string(edited);
    CHECK(back.document.nodes[0].lat == 1.5);
    CHECK(*back.document.nodes[0].tag("literal") == "a \"b\" > c");
}

TEST_CASE("writer: a literal \" or > anywhere in a value as written is kept as written") {
    for (std::size_t length = 1; length <= 20; ++length) {
        for (std::size_t at = 0; at < length; ++at) {
            for (const char special : {'"', '>'}) {
                std::string value(length, 'x');
                value[at] = special;
                const std::string xml = josm_header + "  <node id='1' lat='0' lon='0' note='" + value + "'>\n    <tag k='a' v='" +
                                        value + "' />\n  </node>\n</osm>\n";
                const auto result = read_string(xml);
                CHECK(result.document.raw_tags.size() == 2);
                CHECK(write_string(result.document) == xml);
            }
        }
    }
}

TEST_CASE("writer: the end of the file after </osm> is kept as it was") {
    for (const std::string end : {"", "\n", "\n\n", "  \n\t"}) {
        const std::string xml = josm_header + "  <node id='1' lat='0' lon='0' />\n</osm>" + end;
        CHECK(write_string(read_string(xml).document) == xml);
    }
    const std::string with_comment = josm_header + "</osm>\n<!-- after -->\n";
    CHECK(write_string(read_string(with_comment).document) == with_comment);
}

TEST_CASE("atomic file: written in pieces and patched, in place only on commit") {
    const std::string dir = osmag::test::temp_dir();
    const std::string path = dir + "/planner.osmagp";
    {
        AtomicFile file(path, {});
        file.write("header:????;");
        file.write("body");
        CHECK(file.size() == 16);
        file.write_at(7, "1234");
        CHECK_FALSE(fs::exists(path));  // nothing at the path before commit()
        CHECK(folder_entries(dir).size() == 1);
        file.commit();
    }
    CHECK(osmag::test::read_text(path) == "header:1234;body");
    CHECK(folder_entries(dir) == std::vector<std::string>{"planner.osmagp"});
    // Refused before anything is written: the caller's work is not wasted.
    CHECK_THROWS_WITH(AtomicFile(path, {}), path + " exists; use -O/--overwrite to replace it");
    {
        AtomicFile abandoned(path, {true});
        abandoned.write("half a file");
    }  // destroyed without commit(), as when a writer throws midway
    CHECK(osmag::test::read_text(path) == "header:1234;body");
    CHECK(folder_entries(dir) == std::vector<std::string>{"planner.osmagp"});
    REQUIRE(::chmod(path.c_str(), 0600) == 0);
    {
        AtomicFile replaced(path, {true});
        replaced.write("new");
        replaced.commit();
    }
    CHECK(osmag::test::read_text(path) == "new");
    struct stat info;
    REQUIRE(::stat(path.c_str(), &info) == 0);
    CHECK((info.st_mode & 0777) == 0600);
}
