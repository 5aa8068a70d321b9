// Adversarial input, end to end: the files in tests/fixtures/adversarial/ that cannot be
// read give `osmag validate` exit 2 and exactly one line "osmag: FILE:LINE: problem" (what
// is wrong and, where it helps, what to do); big inputs (100 MB values, nesting bombs)
// made at run time fail fast without eating memory. tests/io/hostile_test.cpp covers the
// reader's messages for the smaller in-memory cases.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"
#include "support/support.hpp"

using namespace osmag::io;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The ReadError that reading `path` throws (the test fails if none is thrown).
ReadError read_file_error(const std::string& path) {
    try {
        read_file(path);
    } catch (const ReadError& e) {
        return e;
    }
    FAIL("no ReadError for " << path);
    throw;  // not reached
}

ReadError read_string_error(const std::string& xml) {
    try {
        read_string(xml, "bomb.osm");
    } catch (const ReadError& e) {
        return e;
    }
    FAIL("no ReadError");
    throw;  // not reached
}

using osmag::test::stderr_of;

std::string nested(int depth, const std::string& inner = "") {
    std::string text;
    for (int i = 0; i < depth; ++i) text += "<n" + std::to_string(i % 10) + ">";
    text += inner;
    for (int i = depth - 1; i >= 0; --i) text += "</n" + std::to_string(i % 10) + ">";
    return text;
}

}  // namespace

TEST_CASE("adversarial: unreadable files are exit 2 with one line naming file, line and problem", "[io][adversarial]") {
    const std::string doctype =
        ":2: DOCTYPE is not allowed in OSM files (a DTD can declare entities that expand without bound or read "
        "other files); remove the <!DOCTYPE ...> declaration";
    const std::vector<std::pair<std::string, std::string>> cases{
        {"empty.osm", ": the file is empty (expected OSM XML)"},
        {"truncated.osm",
         ":6: truncated: the file ends before </osm> (malformed XML: Specification mandates value for attribute re)"},
        {"not_xml.osm", ":1: malformed XML: Document is empty"},
        {"wrong_root.osm", ":2: the root element is <gpx>, not <osm>: this is not an OSM XML file"},
        {"billion_laughs.osm", doctype},
        {"xxe.osm", doctype},
        {"non_utf8.osm",
         ":4: malformed XML: the text is not valid UTF-8 (Bytes: 0xE9 0x20 0xFF 0xFE); save the file as UTF-8, or "
         "name its encoding in <?xml version='1.0' encoding='...'?>"},
    };
    for (const auto& [name, problem] : cases) {
        INFO(name);
        const std::string path = osmag::test::fixture("adversarial/" + name);
        const auto result = osmag::test::run_cli({"validate", path});
        CHECK(result.exit_code == 2);
        CHECK(result.out.empty());
        CHECK(result.err == "osmag: " + path + problem + "\n");
        // The same through the library, without the "osmag: " prefix.
        CHECK(std::string(read_file_error(path).what()) == path + problem);
    }
}

TEST_CASE("adversarial: XXE never puts the local file's content in any output", "[io][adversarial]") {
    const std::string path = osmag::test::fixture("adversarial/xxe.osm");
    const std::string out = osmag::test::temp_dir() + "/out.osm";
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"validate", path}, {"info", path}, {"convert", path, "-o", out}, {"plan", path, "--from", "0,0,1", "--to", "1,1,1"}}) {
        INFO(args[0]);
        const auto result = osmag::test::run_cli(args);
        CHECK(result.exit_code == 2);
        CHECK(result.err.find("root:") == std::string::npos);  // /etc/passwd's first line
        CHECK(result.out.find("root:") == std::string::npos);
        CHECK(result.err.find("DOCTYPE is not allowed") != std::string::npos);
    }
    CHECK_FALSE(std::ifstream(out).good());
}

TEST_CASE("adversarial: a 100 MB attribute value in a file is refused after 10 MB, fast", "[io][adversarial]") {
    const std::string path = osmag::test::temp_dir() + "/huge_value.osm";
    {
        std::ofstream out(path, std::ios::binary);
        out << "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6'>\n  <node id='1' lat='0' lon='0'>\n"
               "    <tag k='note' v='";
        const std::string block(1 << 20, 'x');
        for (int i = 0; i < 100; ++i) out << block;
        out << "' />\n  </node>\n</osm>\n";
    }
    const auto start = std::chrono::steady_clock::now();
    const ReadError e = read_file_error(path);
    CHECK(seconds_since(start) < 5.0);
    CHECK(e.line() == 4);
    CHECK(e.problem() ==
          "too large: a name, start tag, value or text exceeds libxml2's size limits (internal error: Huge input lookup)");
    std::remove(path.c_str());
}

TEST_CASE("adversarial: a 100 MB attribute name is refused the same way", "[io][adversarial]") {
    std::string xml = "<osm version='0.6'>\n<node id='1' lat='0' lon='0' ";
    xml.append(100u << 20, 'k');
    xml += "='v'/></osm>\n";
    const auto start = std::chrono::steady_clock::now();
    const ReadError e = read_string_error(xml);
    CHECK(seconds_since(start) < 5.0);
    CHECK(e.line() == 2);
    CHECK(e.problem().rfind("too large: ", 0) == 0);
    CHECK(e.problem().size() < 200);
}

TEST_CASE("adversarial: unknown elements nested 10 deep are kept verbatim and written back", "[io][adversarial]") {
    const std::string xml = "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='JOSM'>\n  " +
                            nested(10, "text &amp; <!-- c -->") +
                            "\n  <node id='-1' lat='31' lon='121'>\n    " + nested(10, "x") + "\n  </node>\n</osm>\n";
    const auto result = read_string(xml, "nested.osm");
    CHECK(result.document.nodes.size() == 1);
    CHECK(result.diagnostics.count("osm.unknown_element") == 2);
    CHECK(result.diagnostics.size() == 2);
    CHECK(write_string(result.document) == xml);
}

TEST_CASE("adversarial: a nesting bomb is a ReadError at the 257th level, in time and memory", "[io][adversarial]") {
    const ReadError just_over = read_string_error("<osm version='0.6'>\n" + nested(256) + "\n</osm>\n");
    CHECK(just_over.line() == 2);
    CHECK(just_over.problem() ==
          "too deep: elements are nested more than 256 levels (OSM XML needs 3); this is not an OSM file or it is "
          "damaged");
    // 255 levels inside <osm> are the most that is read.
    CHECK_NOTHROW(read_string("<osm version='0.6'>\n" + nested(255) + "\n</osm>\n"));

    // 30 million open elements (90 MB): refused at once instead of growing libxml2's stacks.
    std::string bomb = "<osm version='0.6'>\n";
    bomb.reserve(bomb.size() + 90'000'000);
    for (int i = 0; i < 30'000'000; ++i) bomb += "<a>";
    const auto start = std::chrono::steady_clock::now();
    const ReadError e = read_string_error(bomb);
    CHECK(seconds_since(start) < 2.0);
    CHECK(e.line() == 2);
    CHECK(e.problem().rfind("too deep: ", 0) == 0);
}

TEST_CASE("adversarial: coordinate texts at the edges of what parses", "[io][adversarial]") {
    struct Case {
        const char* text;
        bool usable;
        const char* problem;  // the end of the message when not usable
    };
    const std::vector<Case> cases{
        {"1e308", false, "has lat='1e308', outside [-90, 90]; it has no usable position"},
        {"1e309", false, "has lat='1e309', which is not a finite number; it has no usable position"},
        {"-1e308", false, "has lat='-1e308', outside [-90, 90]; it has no usable position"},
        {"4.9e-324", true, ""},
        {"-0", true, ""},
        {"90", true, ""},
        {"-90.0", true, ""},
        {"90.00000000001", false, "has lat='90.00000000001', outside [-90, 90]; it has no usable position"},
        {"0x1A", false, "has lat='0x1A', which is not a number; it has no usable position"},
        {" 31", false, "has lat=' 31', which is not a number; it has no usable position"},
        {"31,5", false, "has lat='31,5', which is not a number; it has no usable position"},
        {"31.5abc", false, "has lat='31.5abc', which is not a number; it has no usable position"},
        {"NaN", false, "has lat='NaN', which is not a finite number; it has no usable position"},
        {"-inf", false, "has lat='-inf', which is not a finite number; it has no usable position"},
    };
    for (const auto& c : cases) {
        INFO(c.text);
        const auto result = read_string(std::string("<osm version='0.6'>\n<node id='-1' lat='") + c.text +
                                        "' lon='121' />\n</osm>\n");
        REQUIRE(result.document.nodes.size() == 1);
        CHECK(result.document.nodes[0].valid_coordinates == c.usable);
        if (c.usable) {
            CHECK(result.diagnostics.empty());
        } else {
            REQUIRE(result.diagnostics.size() == 1);
            CHECK(result.diagnostics.items()[0].code == "osm.bad_coordinate");
            CHECK(result.diagnostics.items()[0].line == 2);
            CHECK(result.diagnostics.items()[0].message == std::string("node -1 ") + c.problem);
        }
    }
}

TEST_CASE("adversarial: bytes the declared encoding cannot decode are one clear ReadError, nothing on stderr",
          "[io][adversarial]") {
    // Found by fuzz_reader: libxml2 printed "encoding error : input conversion failed …",
    // "I/O error : encoder error" on stderr, and the ReadError said the file was truncated.
    const std::string xml = "<?xml version='1.0' encoding='EUC-JP'?>\n<osm version='0.6'>\n"
                            "<node id='1' lat='0' lon='0'><tag k='a' v='\xff\xff'/></node></osm>\n";
    const std::string problem =
        "malformed XML: the text is not valid EUC-JP (bytes 0xFF 0xFF 0x27 0x2F), the encoding the file declares; "
        "save it as UTF-8, or declare the encoding it is in";
    ReadError e("", 0, "");
    const std::string err = stderr_of([&] { e = read_string_error(xml); });
    CHECK(err.empty());
    CHECK(e.line() == 3);
    CHECK(e.problem() == problem);
    // The same file through the CLI: one line on stderr.
    const std::string path = osmag::test::temp_dir() + "/euc.osm";
    osmag::test::write_text(path, xml);
    const auto result = osmag::test::run_cli({"info", path});
    CHECK(result.exit_code == 2);
    CHECK(result.err == "osmag: " + path + ":3: " + problem + "\n");
    // A file in a declared encoding that decodes is read (and its text is UTF-8).
    const auto latin1 = read_string("<?xml version='1.0' encoding='ISO-8859-1'?>\n<osm version='0.6'>\n"
                                    "<node id='1' lat='0' lon='0'><tag k='name' v='caf\xe9'/></node></osm>\n");
    REQUIRE(latin1.document.nodes.size() == 1);
    CHECK(*latin1.document.nodes[0].tag("name") == "caf\xc3\xa9");
}
