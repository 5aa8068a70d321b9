// Reading OSM XML (0.6) into a raw Document with libxml2's SAX2 push parser: streaming,
// secure by default (no network, no DTD, no entities: a DOCTYPE is refused outright, so
// "billion laughs" and XXE files fail before anything is expanded or loaded). libxml2's
// own size limits stay on (no XML_PARSE_HUGE: a text or attribute value over 10 MB is a
// ReadError), and libxml2 prints nothing: its errors become the ReadError.
//
// Fatal (ReadError "file:line: problem"): the file cannot be opened or read, is empty,
// is not well-formed XML (libxml2's message, e.g. "malformed XML: Opening and ending tag
// mismatch: node line 3 and way"), is truncated ("truncated: the file ends before
// </osm>"), has a DOCTYPE or entity declaration, or its root element is not <osm>;
// elements nested more than 256 levels ("too deep: …"; libxml2 has no depth limit in SAX
// mode, and OSM XML needs 3); bytes the declared encoding cannot decode ("malformed XML:
// the text is not valid ENC (bytes …)"). libxml2's generic messages are captured too, so
// nothing is printed.
//
// Not fatal (ReadResult::diagnostics, each with file, line and elements):
// - osm.bad_coordinate (error): lat / lon missing, not a number, not finite, or outside
//   [-90, 90] / [-180, 180]. The node is kept with valid_coordinates = false.
// - osm.duplicate_id: an id used twice by elements of one type; a warning when both have
//   the same content (coordinates; nodes and tags; members and tags), an error otherwise.
//   Both stay in the document (and the file written back); find_* return the first.
// - osm.missing_node (error): a way refers to a node that is not in the file (once per
//   way and node). osm.way_too_short (error): a way with fewer than 2 nd.
// - osm.bad_id (error): a node, way or relation whose id, or an nd / member whose ref, is
//   missing or not an integer; osm.bad_member (error): a member type other than node,
//   way, relation. Such an element is left out of the map but kept verbatim as an Extra
//   in its place, so that writing the document back loses nothing.
// - osm.bad_tag (warning): a tag without k or v (kept verbatim, not in `tags`);
//   osm.dropped_attribute (warning): other attributes on tag / nd / member (ignored by
//   the model; written back while the child is unchanged); osm.unexpected_content
//   (warning): text, elements or comments inside tag / nd / member (dropped);
//   osm.bad_bounds (warning): a <bounds> that does not parse (Document::bounds stays empty).
// - osm.unknown_element (info): an element OSM does not define, kept verbatim.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "osmag/core/diagnostic.hpp"
#include "osmag/io/document.hpp"

namespace osmag::io {

/// A fatal read problem: the file cannot be opened or is not well-formed OSM XML.
class ReadError : public std::runtime_error {
public:
    ReadError(std::string file, int line, std::string message);
    const std::string& file() const noexcept { return file_; }
    int line() const noexcept { return line_; }
    /// The problem without the "file:line: " prefix.
    const std::string& problem() const noexcept { return problem_; }

private:
    std::string file_;
    int line_;
    std::string problem_;
};

struct ReadResult {
    Document document;
    /// Non-fatal problems found while reading: osm.bad_coordinate, osm.duplicate_id,
    /// osm.missing_node, osm.way_too_short, osm.unknown_element …
    Diagnostics diagnostics;
};

/// Reads `path` in 64 KiB chunks. Throws ReadError when the file cannot be read or is not
/// well-formed, has a DOCTYPE, or its root element is not <osm>. Linear in the file size
/// (ShanghaiTech_merge_2.osm, 865 KB: about 5 ms).
ReadResult read_file(const std::string& path);

/// Reads a document from memory; `source_name` is used in messages.
ReadResult read_string(std::string_view xml, const std::string& source_name = "<string>");

}  // namespace osmag::io
