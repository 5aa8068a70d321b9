// libFuzzer harness: the OSM XML reader and the writer on what it read. Any input is a
// ReadError or a document that writes back without a WriteError, reads again to the same
// counts and diagnostics, and writes again to the same text (the round trip is a fixpoint).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view xml(reinterpret_cast<const char*>(data), size);
    osmag::io::ReadResult first;
    try {
        first = osmag::io::read_string(xml, "fuzz.osm");
    } catch (const osmag::io::ReadError& error) {
        OSMAG_FUZZ_CHECK(error.file() == "fuzz.osm");
        OSMAG_FUZZ_CHECK(error.line() >= 0);
        return 0;
    }
    for (const auto& diagnostic : first.diagnostics) OSMAG_FUZZ_CHECK(!diagnostic.code.empty());
    // A document the reader accepted holds only text XML can carry: writing it succeeds.
    const std::string written = osmag::io::write_string(first.document);
    osmag::io::ReadResult second;
    try {
        second = osmag::io::read_string(written, "written.osm");
    } catch (const osmag::io::ReadError& error) {
        std::fprintf(stderr, "the written document does not read back: %s\n", error.what());
        std::abort();
    }
    OSMAG_FUZZ_CHECK(second.document.nodes.size() == first.document.nodes.size());
    OSMAG_FUZZ_CHECK(second.document.ways.size() == first.document.ways.size());
    OSMAG_FUZZ_CHECK(second.document.relations.size() == first.document.relations.size());
    OSMAG_FUZZ_CHECK(second.document.extras.size() == first.document.extras.size());
    OSMAG_FUZZ_CHECK(second.diagnostics.size() == first.diagnostics.size());
    OSMAG_FUZZ_CHECK(osmag::io::write_string(second.document) == written);
    return 0;
}
