#include "element_builder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

#include "osmag/io/xml_text.hpp"

namespace osmag::io {

namespace {

using sax::chars;

// The text libxml2 writes between JOSM's elements.
constexpr std::string_view top_level_indent = "\n  ";
constexpr std::string_view child_indent = "\n    ";
constexpr std::string_view element_closing_indent = "\n  ";
constexpr std::string_view root_closing_indent = "\n";

bool parse_integer(std::string_view text, ElementId& value) noexcept {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end && !text.empty();
}

enum class NumberProblem { none, missing, not_a_number, not_finite, out_of_range };

NumberProblem parse_coordinate(const std::string* text, double limit, double& value) noexcept {
    if (!text) return NumberProblem::missing;
    const char* begin = text->data();
    const char* end = begin + text->size();
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (text->empty() || ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range))
        return NumberProblem::not_a_number;
    if (ec == std::errc::result_out_of_range || !std::isfinite(value)) return NumberProblem::not_finite;
    if (value < -limit || value > limit) return NumberProblem::out_of_range;
    return NumberProblem::none;
}

std::string describe(NumberProblem problem, const char* name, const std::string* text, const char* range) {
    switch (problem) {
        case NumberProblem::missing: return std::string("has no ") + name + " attribute";
        case NumberProblem::not_a_number: return std::string("has ") + name + "='" + *text + "', which is not a number";
        case NumberProblem::not_finite: return std::string("has ") + name + "='" + *text + "', which is not a finite number";
        case NumberProblem::out_of_range:
            return std::string("has ") + name + "='" + *text + "', outside " + range;
        case NumberProblem::none: break;
    }
    return {};
}

/// Whether `text`, an integer that parsed, is written as the writer writes it (no '+',
/// no leading zeros, no "-0").
bool canonical_integer(std::string_view text) noexcept {
    if (text == "0") return true;
    const std::size_t digits = text[0] == '-' ? 1 : 0;
    return text.size() > digits && text[digits] != '0';
}

bool is_whitespace(std::string_view text) noexcept {
    return std::all_of(text.begin(), text.end(),
                       [](char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; });
}

/// An attribute value as SAX2 hands it over, decoded. Without XML_PARSE_NOENT libxml2
/// passes "&amp;" (and "&#38;") on as the five characters "&#38;", for its tree builder
/// to re-parse; no other '&' can be left in a value, so that is the only fix needed.
std::string decoded_value(const sax::Attribute& attribute) {
    const std::string_view raw = attribute.raw_value();
    if (std::memchr(raw.data(), '&', raw.size()) == nullptr) return std::string(raw);
    std::string value;
    value.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw.compare(i, 5, "&#38;") == 0) {
            value += '&';
            i += 4;
        } else {
            value += raw[i];
        }
    }
    return value;
}

std::string qualified_name(const xmlChar* localname, const xmlChar* prefix) {
    std::string name;
    if (prefix) {
        name += chars(prefix);
        name += ':';
    }
    name += chars(localname);
    return name;
}

std::string ref(ElementType type, ElementId id) { return ElementRef{type, id}.str(); }

void read_attributes(const sax::Attributes& attributes, std::vector<Attribute>& out) {
    out.reserve(out.size() + static_cast<std::size_t>(attributes.size()));
    for (const sax::Attribute attribute : attributes) {
        out.push_back({attribute.prefix() ? qualified_name(attribute.localname(), attribute.prefix())
                                          : std::string(chars(attribute.localname())),
                       decoded_value(attribute)});
    }
}

/// The raw value of attribute `name` when it holds no reference (the common case).
std::optional<std::string_view> raw_attribute(const sax::Attributes& attributes, const xmlChar* name) {
    const auto attribute = attributes.find(name);
    if (!attribute) return std::nullopt;
    return attribute->raw_value();
}

std::optional<std::string> attribute_text(const sax::Attributes& attributes, const xmlChar* name) {
    const auto attribute = attributes.find(name);
    if (!attribute) return std::nullopt;
    return decoded_value(*attribute);
}

/// Whether attribute `i` is `name` (by local name) and its text as written is `text`.
bool attribute_is(const sax::Attributes& attributes, int i, const xmlChar* name, std::string_view text) noexcept {
    return attributes[i].localname() == name && attributes[i].raw_value() == text;
}

}  // namespace

void ElementBuilder::add(Diagnostic diagnostic) { result_.diagnostics.add(std::move(diagnostic)); }

TextIndex ElementBuilder::take_text(std::string_view usual) {
    TextIndex index = default_text;
    if (pending_text_ != usual) {
        const auto [it, inserted] = text_index_.try_emplace(pending_text_, default_text);
        if (inserted) {
            result_.document.texts.push_back(pending_text_);
            it->second = static_cast<TextIndex>(result_.document.texts.size());
        }
        index = it->second;
    }
    pending_text_.clear();
    return index;
}

Element& ElementBuilder::open_element() {
    Document& doc = result_.document;
    switch (open_) {
        case Open::way: return doc.ways.back();
        case Open::relation: return doc.relations.back();
        default: return doc.nodes.back();
    }
}

std::string ElementBuilder::open_element_ref() {
    const Element& element = open_element();
    const ElementType type = open_ == Open::way        ? ElementType::way
                             : open_ == Open::relation ? ElementType::relation
                                                       : ElementType::node;
    return ref(type, element.id);
}

// --- events -------------------------------------------------------------------------------

void ElementBuilder::start(const sax::StartElement& tag, const xmlParserInput* input) {
    const int at_line = line();
    // OSM XML nests 3 levels (osm > node > tag); libxml2's SAX mode has no depth limit,
    // and each level costs memory in its stacks: a 100 MB file of "<a>" would take GBs.
    if (depth_ >= max_element_depth) {
        control_.fail("too deep: elements are nested more than " + std::to_string(max_element_depth) +
                          " levels (OSM XML needs 3); this is not an OSM file or it is damaged",
                      at_line);
        return;
    }
    start_tag_.locate(input);
    if (capture_depth_) {
        capture_start_tag(tag);
        ++depth_;
        return;
    }
    if (depth_ == 0) {
        start_root(tag, at_line);
    } else if (depth_ == 1) {
        start_top_level(tag, at_line);
    } else if (depth_ == 2) {
        start_child(tag, at_line);
    } else {
        drop_nested_element(tag, at_line);
    }
    ++depth_;
}

/// An element inside an nd, tag or member: OSM has none, so it is dropped.
void ElementBuilder::drop_nested_element(const sax::StartElement& tag, int at_line) {
    add(Diagnostic::warning("osm.unexpected_content",
                            "element <" + qualified_name(tag.localname, tag.prefix) +
                                "> inside an nd, tag or member element is not OSM data and is dropped")
            .about(open_element_ref())
            .in(source_, at_line));
    begin_capture(CaptureTarget::discard, default_text, at_line);
    capture_start_tag(tag);
}

void ElementBuilder::end(const xmlChar* localname, const xmlChar* prefix) {
    if (capture_depth_) {
        if (capture_tag_open_) {
            capture_ += capture_tag_raw_ ? "/>" : " />";
            capture_tag_open_ = false;
        } else {
            capture_ += "</";
            capture_ += qualified_name(localname, prefix);
            capture_ += '>';
        }
        if (depth_-- == capture_depth_) finish_capture();
        return;
    }
    --depth_;
    if (depth_ == 1) {
        Element& element = open_element();
        element.closing_text = take_text(element.layout.empty() ? std::string_view() : element_closing_indent);
        element.tags.shrink_to_fit();  // the room appending left: 16 MB of the 100k campus
        open_ = Open::none;
    } else if (depth_ == 0) {
        result_.document.closing_text = take_text(root_closing_indent);
        root_closed_ = true;
    }
}

void ElementBuilder::characters(std::string_view text) {
    if (capture_depth_) {
        close_capture_tag();
        append_escaped_text(capture_, text);
    } else if (depth_ == 1 || depth_ == 2) {
        pending_text_.append(text);
    } else if (depth_ >= 3 && !child_content_reported_ && !is_whitespace(text)) {
        report_child_text();
    }
}

void ElementBuilder::report_child_text() {
    child_content_reported_ = true;
    add(Diagnostic::warning("osm.unexpected_content",
                            "text inside an nd, tag or member element is not OSM data and is dropped")
            .about(open_element_ref())
            .in(source_, line()));
}

void ElementBuilder::comment(const char* text) {
    const int newlines = static_cast<int>(std::count(text, text + std::strlen(text), '\n'));
    if (capture_depth_) {
        close_capture_tag();
        capture_ += "<!--";
        capture_ += text;
        capture_ += "-->";
        return;
    }
    verbatim(Extra::Kind::comment, text, line() - newlines);
}

void ElementBuilder::processing_instruction(const xmlChar* target, const xmlChar* data) {
    std::string text = "<?";
    text += chars(target);
    if (data && *data) {
        text += ' ';
        text += chars(data);
    }
    text += "?>";
    verbatim(Extra::Kind::element, std::move(text), line());
}

/// Places a comment or processing instruction that is not inside a captured element.
void ElementBuilder::verbatim(Extra::Kind kind, std::string text, int at_line) {
    if (capture_depth_) {
        close_capture_tag();
        capture_ += text;
        return;
    }
    Document& doc = result_.document;
    Extra extra{kind, std::move(text), at_line};
    if (depth_ == 0) {
        (root_seen_ ? doc.epilog : doc.prolog).push_back(std::move(extra));
    } else if (depth_ == 1) {
        const TextIndex before = take_text(top_level_indent);
        doc.extras.push_back(std::move(extra));
        doc.layout.push_back({Document::Slot::Kind::extra, static_cast<std::uint32_t>(doc.extras.size() - 1), before});
    } else if (depth_ == 2) {
        const TextIndex before = take_text(child_indent);
        Element& element = open_element();
        element.extras.push_back(std::move(extra));
        element.layout.push_back({ChildSlot::Kind::extra, static_cast<std::uint32_t>(element.extras.size() - 1), before});
    } else {
        add(Diagnostic::warning("osm.unexpected_content", "a comment inside an nd, tag or member element is dropped")
                .about(open_element_ref())
                .in(source_, at_line));
    }
}

void ElementBuilder::take_trailing_text(std::string_view tail) {
    Document& doc = result_.document;
    const std::size_t last_markup = tail.rfind('>');
    if (doc.epilog.empty() && last_markup != std::string_view::npos) {
        const std::string_view after = tail.substr(last_markup + 1);
        if (after != "\n" && is_whitespace(after)) doc.trailing_text = doc.add_text(after);
    }
}

// --- the root and the elements at depth 2 ---------------------------------------------------

void ElementBuilder::start_root(const sax::StartElement& tag, int at_line) {
    if (tag.localname != names_.osm || tag.prefix) {
        control_.fail("the root element is <" + qualified_name(tag.localname, tag.prefix) +
                          ">, not <osm>: this is not an OSM XML file",
                      at_line);
        return;
    }
    root_seen_ = true;
    Document& doc = result_.document;
    auto& list = doc.osm_attributes;
    for (int i = 0; i < tag.namespaces.size(); ++i) {
        const xmlChar* ns_prefix = tag.namespaces.prefix(i);
        list.push_back({ns_prefix ? "xmlns:" + std::string(chars(ns_prefix)) : "xmlns", chars(tag.namespaces.uri(i))});
    }
    read_attributes(tag.attributes, list);
    const bool usual = tag.namespaces.size() == 0 && start_tag_.plain(tag.localname, tag.attributes);
    doc.osm_start_tag = start_tag_.keep_if_unusual(usual, doc.raw_tags,
                                                   [&](std::string& out) { markup::osm_start_tag(out, doc); });
}

void ElementBuilder::start_top_level(const sax::StartElement& tag, int at_line) {
    const bool osm_name = tag.plain_name();
    const bool node = osm_name && tag.localname == names_.node;
    const bool way = osm_name && tag.localname == names_.way;
    const bool relation = osm_name && tag.localname == names_.relation;
    if (node || way || relation) {
        ElementId id = 0;
        const auto raw_id = raw_attribute(tag.attributes, names_.id);
        if (raw_id && parse_integer(*raw_id, id)) {
            start_osm_element(tag, id, at_line);
            return;
        }
        keep_element_without_id(tag, node ? "node" : way ? "way" : "relation", at_line);
        return;
    }
    const TextIndex before = take_text(top_level_indent);
    if (osm_name && tag.localname == names_.bounds) {
        read_bounds(tag.attributes, at_line);
    } else {
        add(Diagnostic::info("osm.unknown_element", "element <" + qualified_name(tag.localname, tag.prefix) +
                                                        "> is not OSM data; it is kept and written back unchanged")
                .in(source_, at_line));
    }
    begin_capture(CaptureTarget::top_level, before, at_line);
    capture_start_tag(tag);
}

void ElementBuilder::keep_element_without_id(const sax::StartElement& tag, const char* type, int at_line) {
    const auto id_text = attribute_text(tag.attributes, names_.id);
    add(Diagnostic::error("osm.bad_id", std::string(type) +
                                            (id_text ? " has id='" + *id_text + "', which is not an integer"
                                                     : " has no id attribute") +
                                            "; it is not part of the map (and is written back unchanged)")
            .in(source_, at_line));
    begin_capture(CaptureTarget::top_level, take_text(top_level_indent), at_line);
    capture_start_tag(tag);
}

/// A node, way or relation with an integer id.
void ElementBuilder::start_osm_element(const sax::StartElement& tag, ElementId id, int at_line) {
    Document& doc = result_.document;
    const TextIndex before = take_text(top_level_indent);
    Element* element;
    if (tag.localname == names_.node) {
        doc.layout.push_back({Document::Slot::Kind::node, static_cast<std::uint32_t>(doc.nodes.size()), before});
        element = &doc.nodes.emplace_back();
        open_ = Open::node;
    } else if (tag.localname == names_.way) {
        doc.layout.push_back({Document::Slot::Kind::way, static_cast<std::uint32_t>(doc.ways.size()), before});
        element = &doc.ways.emplace_back();
        open_ = Open::way;
    } else {
        doc.layout.push_back({Document::Slot::Kind::relation, static_cast<std::uint32_t>(doc.relations.size()), before});
        element = &doc.relations.emplace_back();
        open_ = Open::relation;
    }
    element->id = id;
    element->line = at_line;
    read_attributes(tag.attributes, element->attributes);
    if (open_ == Open::node) read_coordinates(doc.nodes.back());
    const bool usual = start_tag_.plain(tag.localname, tag.attributes);
    element->raw_start_tag = start_tag_.keep_if_unusual(usual, doc.raw_tags, [&](std::string& out) {
        if (open_ == Open::node) markup::start_tag(out, doc.nodes.back());
        else if (open_ == Open::way) markup::start_tag(out, doc.ways.back());
        else markup::start_tag(out, doc.relations.back());
    });
}

void ElementBuilder::read_coordinates(Node& node) {
    const NumberProblem lat = parse_coordinate(node.attribute("lat"), 90.0, node.lat);
    const NumberProblem lon = parse_coordinate(node.attribute("lon"), 180.0, node.lon);
    if (lat == NumberProblem::none && lon == NumberProblem::none) return;
    node.valid_coordinates = false;
    report_bad_coordinates(node);
}

void ElementBuilder::report_bad_coordinates(const Node& node) {
    const std::string* lat_text = node.attribute("lat");
    const std::string* lon_text = node.attribute("lon");
    double ignored = 0;
    const NumberProblem lat = parse_coordinate(lat_text, 90.0, ignored);
    const NumberProblem lon = parse_coordinate(lon_text, 180.0, ignored);
    std::string problem = describe(lat, "lat", lat_text, "[-90, 90]");
    const std::string lon_problem = describe(lon, "lon", lon_text, "[-180, 180]");
    if (!problem.empty() && !lon_problem.empty()) problem += " and ";
    problem += lon_problem;
    add(Diagnostic::error("osm.bad_coordinate",
                          "node " + std::to_string(node.id) + ' ' + problem + "; it has no usable position")
            .about(ref(ElementType::node, node.id))
            .in(source_, node.line));
}

void ElementBuilder::read_bounds(const sax::Attributes& attributes, int at_line) {
    Bounds bounds;
    struct Field {
        const char* name;
        const xmlChar* interned;
        double limit;
        double* value;
    };
    const Field fields[] = {{"minlat", names_.minlat, 90.0, &bounds.minlat},
                            {"minlon", names_.minlon, 180.0, &bounds.minlon},
                            {"maxlat", names_.maxlat, 90.0, &bounds.maxlat},
                            {"maxlon", names_.maxlon, 180.0, &bounds.maxlon}};
    for (const auto& [name, interned, limit, value] : fields) {
        const auto text = attribute_text(attributes, interned);
        if (parse_coordinate(text ? &*text : nullptr, limit, *value) != NumberProblem::none) {
            add(Diagnostic::warning("osm.bad_bounds",
                                    std::string("<bounds> has ") +
                                        (text ? name + std::string("='") + *text + "', not a valid coordinate"
                                              : std::string("no ") + name + " attribute") +
                                        "; the bounds are ignored")
                    .in(source_, at_line));
            return;
        }
    }
    if (!result_.document.bounds) result_.document.bounds = bounds;
}

// --- children: tag, nd, member ----------------------------------------------------------------

void ElementBuilder::start_child(const sax::StartElement& tag, int at_line) {
    Element& element = open_element();
    const Child child{element, take_text(child_indent), tag, at_line};
    const bool osm_name = tag.plain_name();
    if (element.layout.empty()) element.layout.reserve(16);  // spares most regrowth
    if (osm_name && tag.localname == names_.tag) {
        start_tag_child(child);
    } else if (osm_name && open_ == Open::way && tag.localname == names_.nd) {
        start_nd(child);
    } else if (osm_name && open_ == Open::relation && tag.localname == names_.member) {
        start_member(child);
    } else {
        keep_unknown_child(child);
    }
}

void ElementBuilder::keep_unknown_child(const Child& child) {
    keep_child_verbatim(child, Diagnostic::info("osm.unknown_element",
                                                "element <" + qualified_name(child.tag.localname, child.tag.prefix) +
                                                    "> inside " + open_element_ref() +
                                                    " is not OSM data; it is kept and written back unchanged"));
}

void ElementBuilder::add_child_slot(const Child& child, ChildSlot::Kind kind, std::size_t index, RawTagIndex raw) {
    child.element.layout.push_back({kind, static_cast<std::uint32_t>(index), child.before, raw});
    child_content_reported_ = false;
}

/// Reports `diagnostic` about the open element and keeps the child as written.
void ElementBuilder::keep_child_verbatim(const Child& child, Diagnostic diagnostic) {
    add(std::move(diagnostic).about(open_element_ref()).in(source_, child.line));
    begin_capture(CaptureTarget::child, child.before, child.line);
    capture_start_tag(child.tag);
}

void ElementBuilder::start_tag_child(const Child& child) {
    const sax::Attributes& attributes = child.tag.attributes;
    auto key = attribute_text(attributes, names_.k);
    auto value = attribute_text(attributes, names_.v);
    if (!key || !value) {
        keep_bad_tag(child, key.has_value());
        return;
    }
    warn_other_attributes(attributes, {names_.k, names_.v}, "tag", child.line);
    Element& element = child.element;
    element.tags.push_back({*key, *value});
    const TagView tag = element.tags.back();
    const bool usual = attributes.size() == 2 && attributes[0].localname() == names_.k &&
                       attributes[1].localname() == names_.v && start_tag_.plain(child.tag.localname, attributes);
    const RawTagIndex raw = start_tag_.keep_if_unusual(usual, result_.document.raw_tags, [&](std::string& out) {
        markup::start_tag(out, tag, {ElementType::node, 0});
    });
    add_child_slot(child, ChildSlot::Kind::tag, element.tags.size() - 1, raw);
}

void ElementBuilder::keep_bad_tag(const Child& child, bool has_key) {
    keep_child_verbatim(child, Diagnostic::warning("osm.bad_tag", open_element_ref() + " has a <tag> without " +
                                                                      (has_key ? "v" : "k") +
                                                                      "; it is ignored (and written back unchanged)"));
}

void ElementBuilder::start_nd(const Child& child) {
    const sax::Attributes& attributes = child.tag.attributes;
    const auto raw = raw_attribute(attributes, names_.ref);
    ElementId id = 0;
    if (!raw || !parse_integer(*raw, id)) {
        keep_bad_ref(child, "an <nd>", "way");
        return;
    }
    warn_other_attributes(attributes, {names_.ref}, "nd", child.line);
    auto& way = result_.document.ways.back();
    if (way.nodes.empty()) way.nodes.reserve(8);
    way.nodes.push_back(id);
    const bool usual = attributes.size() == 1 && attributes[0].localname() == names_.ref && canonical_integer(*raw) &&
                       start_tag_.plain(child.tag.localname, attributes);
    const RawTagIndex raw_tag = start_tag_.keep_if_unusual(usual, result_.document.raw_tags,
                                                           [&](std::string& out) { markup::nd_start_tag(out, id); });
    add_child_slot(child, ChildSlot::Kind::nd, way.nodes.size() - 1, raw_tag);
}

/// An nd or member whose ref is missing or not an integer.
void ElementBuilder::keep_bad_ref(const Child& child, const char* what, const char* owner_kind) {
    const auto text = attribute_text(child.tag.attributes, names_.ref);
    keep_child_verbatim(child, Diagnostic::error("osm.bad_id", open_element_ref() + " has " + what + " " +
                                                                   (text ? "with ref='" + *text + "', which is not an integer"
                                                                         : "without ref") +
                                                                   "; it is left out of the " + owner_kind +
                                                                   " (and written back unchanged)"));
}

void ElementBuilder::start_member(const Child& child) {
    const sax::Attributes& attributes = child.tag.attributes;
    const auto type = attribute_text(attributes, names_.type);
    const auto text = attribute_text(attributes, names_.ref);
    ElementId id = 0;
    if (!type || (*type != "node" && *type != "way" && *type != "relation")) {
        keep_bad_member_type(child, type ? type->c_str() : nullptr);
        return;
    }
    if (!text || !parse_integer(*text, id)) {
        keep_bad_ref(child, "a <member>", "relation");
        return;
    }
    warn_other_attributes(attributes, {names_.type, names_.ref, names_.role}, "member", child.line);
    Member member;
    member.type = *type == "node" ? ElementType::node : *type == "way" ? ElementType::way : ElementType::relation;
    member.ref = id;
    if (auto role = attribute_text(attributes, names_.role)) member.role = std::move(*role);
    auto& relation = result_.document.relations.back();
    relation.members.push_back(std::move(member));
    const Member& added = relation.members.back();
    number_.clear();
    markup::append_number(number_, id);
    const bool usual = attributes.size() == 3 && attributes[0].localname() == names_.type &&
                       attribute_is(attributes, 1, names_.ref, number_) && attributes[2].localname() == names_.role &&
                       start_tag_.plain(child.tag.localname, attributes);
    const RawTagIndex raw = start_tag_.keep_if_unusual(usual, result_.document.raw_tags, [&](std::string& out) {
        markup::start_tag(out, added, {ElementType::relation, relation.id});
    });
    add_child_slot(child, ChildSlot::Kind::member, relation.members.size() - 1, raw);
}

void ElementBuilder::keep_bad_member_type(const Child& child, const char* type) {
    keep_child_verbatim(child, Diagnostic::error("osm.bad_member",
                                                 open_element_ref() + " has a <member> " +
                                                     (type ? "of type '" + std::string(type) + "'" : "without type") +
                                                     " (expected node, way or relation); it is left out of the relation"));
}

void ElementBuilder::warn_other_attributes(const sax::Attributes& attributes,
                                           std::initializer_list<const xmlChar*> known, const char* what,
                                           int at_line) {
    if (attributes.size() <= static_cast<int>(known.size())) {
        const bool all_known = std::all_of(attributes.begin(), attributes.end(), [&](const sax::Attribute attribute) {
            return !attribute.prefix() && std::find(known.begin(), known.end(), attribute.localname()) != known.end();
        });
        if (all_known) return;
    }
    report_other_attributes(what, at_line);
}

void ElementBuilder::report_other_attributes(const char* what, int at_line) {
    const std::string owner = open_element_ref();
    add(Diagnostic::warning("osm.dropped_attribute", std::string("a <") + what + "> of " + owner +
                                                         " has attributes other than the OSM ones; they are ignored")
            .about(owner)
            .in(source_, at_line));
}

// --- verbatim capture -------------------------------------------------------------------------

void ElementBuilder::begin_capture(CaptureTarget target, TextIndex before, int at_line) {
    capture_target_ = target;
    capture_text_ = before;
    capture_line_ = at_line;
    capture_.clear();
    capture_tag_open_ = false;
    capture_depth_ = depth_ + 1;
}

void ElementBuilder::close_capture_tag() {
    if (capture_tag_open_) {
        capture_ += '>';
        capture_tag_open_ = false;
    }
}

void ElementBuilder::capture_start_tag(const sax::StartElement& tag) {
    close_capture_tag();
    capture_tag_open_ = true;
    capture_tag_raw_ = start_tag_.found();
    if (start_tag_.found()) {  // as written: the tag parsed, so it is well-formed
        capture_ += start_tag_.text();
        return;
    }
    capture_ += '<';
    capture_ += qualified_name(tag.localname, tag.prefix);
    for (int i = 0; i < tag.namespaces.size(); ++i) {
        capture_ += " xmlns";
        if (tag.namespaces.prefix(i)) {
            capture_ += ':';
            capture_ += chars(tag.namespaces.prefix(i));
        }
        capture_ += "='";
        append_escaped_attribute(capture_, chars(tag.namespaces.uri(i)));
        capture_ += '\'';
    }
    for (const sax::Attribute attribute : tag.attributes) {
        capture_ += ' ';
        capture_ += qualified_name(attribute.localname(), attribute.prefix());
        capture_ += "='";
        append_escaped_attribute(capture_, decoded_value(attribute));
        capture_ += '\'';
    }
}

void ElementBuilder::finish_capture() {
    capture_depth_ = 0;
    Document& doc = result_.document;
    Extra extra{Extra::Kind::element, std::move(capture_), capture_line_};
    capture_.clear();
    if (capture_target_ == CaptureTarget::top_level) {
        doc.extras.push_back(std::move(extra));
        doc.layout.push_back({Document::Slot::Kind::extra, static_cast<std::uint32_t>(doc.extras.size() - 1), capture_text_});
    } else if (capture_target_ == CaptureTarget::child) {
        Element& element = open_element();
        element.extras.push_back(std::move(extra));
        element.layout.push_back(
            {ChildSlot::Kind::extra, static_cast<std::uint32_t>(element.extras.size() - 1), capture_text_});
    }
}

}  // namespace osmag::io
