#include "markup.hpp"

#include <charconv>
#include <type_traits>

#include "osmag/io/writer.hpp"
#include "osmag/io/xml_text.hpp"

namespace osmag::io::markup {

namespace {

bool parses_to(const std::string& text, ElementId id) noexcept {
    ElementId value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end && value == id;
}

bool parses_to(const std::string& text, double number) noexcept {
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end && !text.empty() && value == number;
}

/// Shortest fixed-point text that reads back as exactly `value` (no exponent: not every
/// OSM reader accepts one).
void append_coordinate(std::string& out, double value) {
    char buffer[512];  // enough for any double in fixed notation
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
    out.append(buffer, result.ptr);
}

[[noreturn]] void unwritable(std::string_view attribute, const ElementRef& owner) {
    throw WriteError("cannot write attribute " + std::string(attribute) + " of " + owner.str() +
                     " as XML: it is not valid UTF-8 or holds a control character that XML 1.0 cannot represent");
}

void attribute(std::string& out, std::string_view name, std::string_view value, const ElementRef& owner) {
    out += ' ';
    out += name;
    out += "='";
    if (!append_escaped_attribute(out, value)) unwritable(name, owner);
    out += '\'';
}

template <typename Number>
void number_attribute(std::string& out, const char* name, Number value) {
    out += ' ';
    out += name;
    out += "='";
    if constexpr (std::is_same_v<Number, double>) {
        append_coordinate(out, value);
    } else {
        append_number(out, value);
    }
    out += '\'';
}

void element_start_tag(std::string& out, const char* name, const Element& element, const Node* node,
                       const ElementRef& owner) {
    out += '<';
    out += name;
    if (element.attributes.empty()) {
        number_attribute(out, "id", element.id);
        if (node) {
            number_attribute(out, "lat", node->lat);
            number_attribute(out, "lon", node->lon);
        }
        return;
    }
    if (!element.attribute("id")) number_attribute(out, "id", element.id);
    bool lat_seen = false, lon_seen = false;
    for (const Attribute& a : element.attributes) {
        if (a.name == "id") {
            if (parses_to(a.value, element.id)) attribute(out, a.name, a.value, owner);
            else number_attribute(out, "id", element.id);
        } else if (node && (a.name == "lat" || a.name == "lon")) {
            const bool lat = a.name == "lat";
            (lat ? lat_seen : lon_seen) = true;
            const double value = lat ? node->lat : node->lon;
            // Text that never parsed (an invalid node) is kept as it was.
            if (!node->valid_coordinates || parses_to(a.value, value)) attribute(out, a.name, a.value, owner);
            else number_attribute(out, lat ? "lat" : "lon", value);
        } else {
            attribute(out, a.name, a.value, owner);
        }
    }
    if (node && node->valid_coordinates) {
        if (!lat_seen) number_attribute(out, "lat", node->lat);
        if (!lon_seen) number_attribute(out, "lon", node->lon);
    }
}

}  // namespace

void append_number(std::string& out, ElementId number) {
    char buffer[24];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, number);
    out.append(buffer, result.ptr);
}

void start_tag(std::string& out, const Node& node) {
    element_start_tag(out, "node", node, &node, {ElementType::node, node.id});
}

void start_tag(std::string& out, const Way& way) { element_start_tag(out, "way", way, nullptr, {ElementType::way, way.id}); }

void start_tag(std::string& out, const Relation& relation) {
    element_start_tag(out, "relation", relation, nullptr, {ElementType::relation, relation.id});
}

void start_tag(std::string& out, TagView tag, const ElementRef& owner) {
    out += "<tag";
    attribute(out, "k", tag.key, owner);
    attribute(out, "v", tag.value, owner);
}

void osm_start_tag(std::string& out, const Document& document) {
    out += "<osm";
    if (document.osm_attributes.empty()) {
        out += " version='0.6' generator='JOSM'";
        return;
    }
    for (const Attribute& a : document.osm_attributes) {
        out += ' ';
        out += a.name;
        out += "='";
        if (!append_escaped_attribute(out, a.value))
            throw WriteError("cannot write attribute " + a.name +
                             " of <osm> as XML: it is not valid UTF-8 or holds a control character that XML 1.0 "
                             "cannot represent");
        out += '\'';
    }
}

void nd_start_tag(std::string& out, ElementId ref) {
    out += "<nd";
    number_attribute(out, "ref", ref);
}

void start_tag(std::string& out, const Member& member, const ElementRef& owner) {
    out += "<member type='";
    out += to_string(member.type);
    out += '\'';
    number_attribute(out, "ref", member.ref);
    attribute(out, "role", member.role, owner);
}

std::uint64_t fingerprint(std::string_view text) noexcept {
    std::uint64_t hash = 14695981039346656037ull;
    for (const char c : text) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 1099511628211ull;
    }
    return hash;
}

}  // namespace osmag::io::markup
