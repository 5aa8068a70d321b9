// Internal to osmag_io: the start tags the writer makes of elements, shared with the
// reader so that it can tell which start tags in a file differ from them (RawStartTag).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "osmag/io/document.hpp"

namespace osmag::io::markup {

/// Appends "<node id='…' …" (no closing '>' or " />"), as the writer writes it: every
/// attribute in order with its original text, except id / lat / lon whose text no longer
/// parses to the member. Throws WriteError when a value cannot be written as XML.
void start_tag(std::string& out, const Node& node);
void start_tag(std::string& out, const Way& way);
void start_tag(std::string& out, const Relation& relation);
/// "<tag k='…' v='…'", "<nd ref='…'", "<member type='…' ref='…' role='…'"; `owner` names
/// the element in messages.
void start_tag(std::string& out, TagView tag, const ElementRef& owner);
void nd_start_tag(std::string& out, ElementId ref);
void start_tag(std::string& out, const Member& member, const ElementRef& owner);

/// Appends "<osm version='0.6' …" (the document's attributes; JOSM's for a new document).
void osm_start_tag(std::string& out, const Document& document);

/// Appends `number` as the writer writes ids: shortest decimal text.
void append_number(std::string& out, ElementId number);

/// 64-bit FNV-1a of `text`.
std::uint64_t fingerprint(std::string_view text) noexcept;

}  // namespace osmag::io::markup
