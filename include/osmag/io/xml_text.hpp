// Escaping text for XML 1.0 output, as JOSM does it (shared by the OSM writer and by
// anything else that writes XML or SVG).
#pragma once

#include <string>
#include <string_view>

namespace osmag::io {

/// Appends `text` escaped for an attribute value in single or double quotes: & < > ' "
/// become entity references, tab / newline / carriage return numeric references (so they
/// survive attribute-value normalisation). Returns false, leaving `out` partly appended,
/// when `text` is not valid UTF-8 or holds a character that XML 1.0 cannot represent at
/// all (the other C0 controls, U+FFFE, U+FFFF). O(size of text).
bool append_escaped_attribute(std::string& out, std::string_view text);

/// Appends `text` escaped for character data: & < and carriage return, and > where it
/// ends "]]>". Same checks and result as append_escaped_attribute.
bool append_escaped_text(std::string& out, std::string_view text);

/// Whether `text` can be written as `<!--text-->`: valid UTF-8 of XML characters, no
/// "--" and no trailing '-'.
bool valid_comment_text(std::string_view text) noexcept;

}  // namespace osmag::io
