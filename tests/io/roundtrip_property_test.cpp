// Round trip as a property: the feature fixture is written back byte for byte, and
// hundreds of mutated copies of it (cut, bytes replaced, inserted, deleted) are either a
// clean ReadError or read, write, and read back to the same document.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"
#include "support/support.hpp"

using namespace osmag::io;

TEST_CASE("round trip: the feature fixture is written back byte for byte") {
    const std::string path = osmag::test::fixture("io/features.osm");
    const std::string original = osmag::test::read_text(path);
    const auto result = read_file(path);
    const Document& doc = result.document;
    REQUIRE(result.diagnostics.size() == 1);
    CHECK(result.diagnostics.items()[0].code == "osm.unknown_element");
    CHECK(result.diagnostics.items()[0].line == 38);
    CHECK(doc.nodes.size() == 4);
    CHECK(doc.ways.size() == 2);
    CHECK(doc.relations.size() == 1);
    CHECK(doc.extras.size() == 4);  // bounds, two comments, changeset
    CHECK(doc.raw_tags.size() == 3);  // "' >", "'/>" and double quotes
    REQUIRE(doc.bounds.has_value());
    CHECK(doc.bounds->maxlon == 121.592);
    CHECK(*doc.ways[0].tag("name:zh") == "信息科学与技术学院");
    CHECK(write_string(doc) == original);
}

TEST_CASE("round trip: mutated files are a ReadError or survive write and read unchanged") {
    const std::string original = osmag::test::read_text(osmag::test::fixture("io/features.osm"));
    std::mt19937_64 random(20261213);
    const std::string alphabet = "<>&'\"/=!-?[] \n\tax0\xff\xc3";
    int read = 0, refused = 0, identical = 0;
    for (int round = 0; round < 600; ++round) {
        std::string text = original;
        const int mode = round % 4;
        if (mode == 0) {
            text.resize(random() % text.size());
        } else {
            for (int edits = 1 + static_cast<int>(random() % 4); edits > 0; --edits) {
                const std::size_t at = random() % text.size();
                const char c = alphabet[random() % alphabet.size()];
                if (mode == 1) text[at] = c;
                else if (mode == 2) text.insert(at, 1, c);
                else text.erase(at, 1 + random() % 3);
            }
        }
        ReadResult first;
        try {
            first = read_string(text, "mutated.osm");
        } catch (const ReadError& e) {
            ++refused;
            CHECK(e.file() == "mutated.osm");
            continue;
        }
        ++read;
        std::string written;
        REQUIRE_NOTHROW(written = write_string(first.document));
        identical += written == text;
        const auto second = read_string(written, "written.osm");
        CHECK(second.document.nodes.size() == first.document.nodes.size());
        CHECK(second.document.ways.size() == first.document.ways.size());
        CHECK(second.document.extras.size() == first.document.extras.size());
        CHECK(second.diagnostics.size() == first.diagnostics.size());
        CHECK(write_string(second.document) == written);
    }
    // The seed is fixed: these are exact. Well-formed mutants come back byte for byte
    // but where the parse does not tell (&gt; in text, spaces inside end tags).
    CHECK(read + refused == 600);
    CHECK(read == 112);
    CHECK(identical == 111);
}
