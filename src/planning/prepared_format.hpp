// The prepared planner file's layout (internal), shared by its writer (prepared.cpp) and
// reader (prepared_load.cpp): a 32-byte prefix — magic, format version, byte order mark,
// payload size, payload checksum (XXH3) — then the payload's sections, each opening with
// a four-letter tag and its length: INFO, DOCU, GRPH, COST, PGRF, LAND, HIER, CELL, STAT.
#pragma once

#include <cstddef>
#include <cstdint>

#include "osmag/core/binary.hpp"
#include "osmag/io/document.hpp"
#include "osmag/planning/prepared.hpp"

namespace osmag::planning {

inline constexpr char prepared_magic[8] = {'O', 'S', 'M', 'A', 'G', 'P', 'R', 'P'};
inline constexpr std::uint32_t prepared_byte_order_mark = 0x01020304u;
inline constexpr std::size_t prepared_prefix_size = 8 + 4 + 4 + 8 + 8;

/// INFO: versions, the source's path, size and checksum, the options checksum, the
/// profile, the options.
void put_info_section(BinaryWriter& out, const PreparedInfo& info);
void get_info_section(BinaryReader& in, PreparedInfo& info);
/// DOCU: the document's source name and way count, then each way's id, line and tags, in
/// order. Read in two steps: the header (the source name; returns the way count, which is
/// all the graph needs to be read), and the ways (beside the graph, on another thread:
/// `count` of them, constructed there), then reindexed.
void put_document_section(BinaryWriter& out, const io::Document& document);
std::size_t read_document_header(BinaryReader& in, io::Document& document);
void read_document_ways(BinaryReader& in, io::Document& document, std::size_t count);

}  // namespace osmag::planning
