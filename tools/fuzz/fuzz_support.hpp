// Shared by the libFuzzer harnesses: splitting an input into the map text and the bytes
// that drive the query points, and the check that turns a broken invariant into a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "osmag/io/reader.hpp"
#include "osmag/model/map.hpp"

namespace osmag::fuzz {

/// Inputs of fuzz_plan (and fuzz_validate) are "<map XML>" or "<map XML>\0<query bytes>":
/// the seed corpus (plain .osm files) has no NUL, so every seed is a map as it is, and
/// libFuzzer reaches the query bytes by inserting a NUL. libxml2 refuses NUL bytes in a
/// document anyway, so the split loses nothing.
struct SplitInput {
    std::string_view xml;
    const std::uint8_t* query = nullptr;
    std::size_t query_size = 0;
};

/// The map of an input, or nullptr when it does not read (a ReadError is a clean answer,
/// not a finding). Only harnesses that link osmag_model call it.
inline std::unique_ptr<model::Map> load_map(std::string_view xml) {
    try {
        return model::Map::from_string(xml, "fuzz.osm");
    } catch (const io::ReadError&) {
        return nullptr;
    }
}

inline SplitInput split_input(const std::uint8_t* data, std::size_t size) {
    SplitInput split;
    const void* nul = std::memchr(data, 0, size);
    if (!nul) {
        split.xml = std::string_view(reinterpret_cast<const char*>(data), size);
        return split;
    }
    const auto at = static_cast<std::size_t>(static_cast<const std::uint8_t*>(nul) - data);
    split.xml = std::string_view(reinterpret_cast<const char*>(data), at);
    split.query = data + at + 1;
    split.query_size = size - at - 1;
    return split;
}

/// Aborts (a libFuzzer finding with the input saved) when an invariant of the library is
/// broken; unlike assert() it stays on in every build type.
#define OSMAG_FUZZ_CHECK(condition)                                                       \
    do {                                                                                  \
        if (!(condition)) {                                                               \
            std::fprintf(stderr, "%s:%d: invariant broken: %s\n", __FILE__, __LINE__, #condition); \
            std::abort();                                                                 \
        }                                                                                 \
    } while (false)

/// Invariants about results (hierarchical = flat, path length ≥ distance) are checked only
/// with OSMAG_FUZZ_INVARIANTS=1: they are findings for the planner's owner, while crashes,
/// leaks, hangs and sanitizer reports are always findings.
inline bool check_invariants() {
    static const bool enabled = [] {
        const char* value = std::getenv("OSMAG_FUZZ_INVARIANTS");
        return value && std::strcmp(value, "0") != 0;
    }();
    return enabled;
}

}  // namespace osmag::fuzz
