// Regression tests for what fuzzing (tools/fuzz.sh) found in the reader and the writer.
// Each minimised input is in tests/fixtures/adversarial/fuzz/reader_*.osm; every one of
// them must pass fuzz_reader's round-trip invariant (tools/fuzz/fuzz_reader.cpp): read,
// write, read again to the same counts, write again to the same text.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"
#include "support/support.hpp"

using namespace osmag::io;

namespace {

std::vector<std::string> reader_findings() {
    std::vector<std::string> paths;
    for (const auto& entry : std::filesystem::directory_iterator(osmag::test::fixture("adversarial/fuzz"))) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("reader_", 0) == 0) paths.push_back(entry.path().string());
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

}  // namespace

TEST_CASE("fuzz findings: every reader finding survives the round trip", "[io][adversarial][fuzz]") {
    const auto paths = reader_findings();
    CHECK(paths.size() >= 1);
    for (const auto& path : paths) {
        INFO(path);
        const std::string original = osmag::test::read_text(path);
        ReadResult first;
        try {
            first = read_string(original, "finding.osm");
        } catch (const ReadError&) {
            continue;  // refusing is fine; what is read must write back
        }
        std::string written;
        REQUIRE_NOTHROW(written = write_string(first.document));
        ReadResult second;
        REQUIRE_NOTHROW(second = read_string(written, "written.osm"));
        CHECK(second.document.nodes.size() == first.document.nodes.size());
        CHECK(second.document.ways.size() == first.document.ways.size());
        CHECK(second.document.extras.size() == first.document.extras.size());
        CHECK(second.diagnostics.size() == first.diagnostics.size());
        CHECK(write_string(second.document) == written);
    }
}

TEST_CASE("fuzz finding: a carriage return after </osm> is written as it was, not as a character reference", "[io][adversarial][fuzz]") {
    // Written as "</osm>&#xD;" before: a character reference after the root element is not
    // XML, so the written file did not read back ("Extra content at the end").
    const std::string original = osmag::test::read_text(osmag::test::fixture("adversarial/fuzz/reader_cr_after_root.osm"));
    REQUIRE(original == "<osm version='0.6'>\n</osm>\r");
    const auto read = read_string(original);
    const std::string written = write_string(read.document);
    CHECK(written == "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6'>\n</osm>\r");
    CHECK_NOTHROW(read_string(written));
    // CRLF at the end too.
    CHECK(write_string(read_string("<osm version='0.6'>\n</osm>\r\n").document) ==
          "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6'>\n</osm>\r\n");
    // Text that is not white space cannot follow the root element: a WriteError, not a file
    // no parser reads.
    Document edited = read.document;
    edited.trailing_text = edited.add_text("junk");
    CHECK_THROWS_WITH(write_string(edited),
                      "cannot write the text after </osm> as XML: only white space may follow the root element");
}

TEST_CASE("fuzz finding: a start tag cut by a control byte after the first 64 KiB reads no freed buffer",
          "[io][adversarial][fuzz]") {
    // libxml2 reports <node id='-1' ... \x01 to the SAX handler before it fails, standing on
    // the \x01: the scanner found no tag there but compared the previous tag's text, which
    // lay in the buffer libxml2 reallocated for the second 64 KiB chunk (a use after free
    // that ASan, in the hardening stage, reports).
    const std::string head = "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='JOSM'>\n";
    const std::string filler = "  <node id='-9' lat='1' lon='2' />\n";
    for (const std::string cut : {"<node id='-1' lat='1' lon='2' \x01/>", "<node \x01/>",
                                  "<way id='-2'>\n<tag k='a' v='b' \x02/>"}) {
        INFO(cut);
        std::string xml = head;
        while (xml.size() + filler.size() < 64 * 1024 - 100) xml += filler;
        const long lines_before = std::count(xml.begin(), xml.end(), '\n');
        xml.append(64 * 1024 + 100 - xml.size(), ' ');  // the cut tag lies in the second chunk
        xml += cut + "\n</osm>\n";
        const long cut_line = lines_before + 1 + std::count(cut.begin(), cut.end(), '\n');
        const std::string element = cut.find("<tag") == std::string::npos ? "node" : "tag";
        try {
            read_string(xml, "cut.osm");
            FAIL("read a start tag cut by a control byte");
        } catch (const ReadError& error) {
            CHECK(error.line() == cut_line);
            CHECK(error.problem() == "malformed XML: Couldn't find end of Start Tag " + element);
        }
    }
}
