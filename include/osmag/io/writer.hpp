// Writing a Document back as OSM XML in JOSM's layout: <?xml version='1.0'
// encoding='UTF-8'?>, <osm version='0.6' generator='JOSM'> for a new document, two-space
// indent, single-quoted attributes, "<tag k='…' v='…' />", "<nd ref='…' />", empty
// elements as "<node … />", comments "<!--text-->" in their place. Values are escaped as
// JOSM does (& < > ' " and tab, newline, carriage return as numeric references); text
// that XML 1.0 cannot hold at all (other control characters, invalid UTF-8, "--" in a
// comment) is a WriteError rather than a file no parser reads. The white space after
// </osm> is written as read (a carriage return too); other text there is a WriteError.
//
// A document read from a file is written back byte for byte while unchanged (both real
// maps are): the text between elements and unusual start tags are kept (Document::texts,
// RawStartTag), and edits win over kept text (id / lat / lon text only while it still
// parses to the member; a raw start tag only while the element renders as when read).
// Elements and children without a layout slot (added ones) go after the last of their
// kind, in JOSM's indentation. New nodes (no attributes) get id, lat, lon, with the
// shortest fixed-point text that reads back exactly.
#pragma once

#include <ostream>
#include <stdexcept>
#include <string>

#include "osmag/io/document.hpp"

namespace osmag::io {

class WriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct WriteOptions {
    /// Replace `path` if it exists. Without it an existing file is never touched.
    bool overwrite = false;
};

/// Serialises the document to a string. O(size of the document).
std::string write_string(const Document& document);
void write_stream(const Document& document, std::ostream& out);

/// Writes atomically: the whole text is made first (a document that cannot be written
/// never touches the disk), then a temporary file in the same folder (mkstemp), written,
/// fsync'ed, and renamed onto `path` (with overwrite) or hard-linked to it (without, so a
/// file that appeared meanwhile is not replaced either). An existing file keeps its
/// permissions; a new one gets 0666 & ~umask. On any failure the temporary file is
/// removed and an existing `path` is left untouched. Throws WriteError: "<path> exists;
/// use -O/--overwrite to replace it", folder missing or not writable, disk full.
void write_file(const Document& document, const std::string& path, const WriteOptions& options = {});

/// The same atomic replacement for any text content (JSON, SVG … written by the CLI);
/// io::AtomicFile (atomic_file.hpp) writes a file in pieces the same way.
void write_text_file_atomically(const std::string& content, const std::string& path,
                                const WriteOptions& options = {});

}  // namespace osmag::io
