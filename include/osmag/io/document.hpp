// Stage 1 of the two-stage I/O (Lanelet2): the raw OSM XML document, exactly as written,
// with no osmAG interpretation and no CGAL. Everything needed to write the file back
// losslessly is kept: every attribute in its order and original text, tags, nd refs,
// relation members, comments and unknown elements in their place, the text between
// elements (indentation, blank lines) and source lines, so that a JOSM file read and
// written back unchanged is byte-identical.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "osmag/io/tag_list.hpp"

namespace osmag::io {

using ElementId = std::int64_t;

enum class ElementType { node, way, relation };

/// "node", "way", "relation".
const char* to_string(ElementType type) noexcept;

/// An OSM-style element reference, printed as "way/-179257".
struct ElementRef {
    ElementType type = ElementType::node;
    ElementId id = 0;
    std::string str() const;
    friend bool operator==(const ElementRef& a, const ElementRef& b) noexcept {
        return a.type == b.type && a.id == b.id;
    }
};

struct Attribute {
    std::string name;
    std::string value;  ///< the original text, unescaped
};

/// A comment or an element this reader does not model, kept verbatim for writing back.
/// Elements kept this way: unknown elements (`bounds` too), processing instructions, and
/// node/way/relation/nd/member elements whose id or ref is not an integer (osm.bad_id).
struct Extra {
    enum class Kind { comment, element };
    Kind kind = Kind::comment;
    /// comment: the text between "<!--" and "-->", exactly; element: its outer XML (start
    /// tags as written, text re-escaped, end tags without inner spacing).
    std::string text;
    int line = 0;  ///< 1-based line where it starts, 0 for new ones
};

/// Index into Document::texts of the character data (indentation) written before a child
/// or an end tag; `default_text` means JOSM's layout (newline and two spaces per level).
/// Elements added by code leave it at default_text and get JOSM's indentation.
using TextIndex = std::uint32_t;
constexpr TextIndex default_text = 0;

/// A start tag exactly as it was in the file, kept for the few elements whose start tag
/// differs from what the writer makes of them (other spacing, quotes, attribute order,
/// number text of nd refs ...). The writer uses it while the element still renders to
/// the same start tag as when it was read (edits win).
struct RawStartTag {
    std::string text;               ///< from '<' up to, not including, the closing '>' or '/>'
    std::uint64_t fingerprint = 0;  ///< of the start tag the writer made of the element as read
};

/// Index into Document::raw_tags (i refers to raw_tags[i - 1]); `no_raw_tag` for none.
using RawTagIndex = std::uint32_t;
constexpr RawTagIndex no_raw_tag = 0;

/// Where a child sits among its siblings, so mixed nd/tag/comment order survives a save.
struct ChildSlot {
    enum class Kind : std::uint8_t { nd, tag, member, extra };
    Kind kind;
    std::uint32_t index;  ///< index into the element's vector of that kind
    TextIndex text = default_text;  ///< the text before this child
    RawTagIndex raw = no_raw_tag;   ///< the child's start tag as written, when unusual
};

/// Members common to node, way and relation.
struct Element {
    ElementId id = 0;
    /// Every attribute in file order with its original text, including id (and lat/lon).
    /// The writer uses the text of id/lat/lon only while it still parses to the current
    /// numeric member, so edits of `id`, `lat`, `lon` win over stale text.
    std::vector<Attribute> attributes;
    TagList tags;
    std::vector<Extra> extras;    ///< comments / unknown children inside the element
    /// Child order as read. The writer skips slots whose index is out of range; children
    /// that no slot lists (added later) are written after the last slot of their kind, or,
    /// when their kind has no slot, in JOSM order (nd/member, then tag, then extras).
    std::vector<ChildSlot> layout;
    TextIndex closing_text = default_text;  ///< the text before the end tag
    RawTagIndex raw_start_tag = no_raw_tag;  ///< the start tag as written, when unusual
    int line = 0;                  ///< 1-based source line of the start tag, 0 for new elements

    /// JOSM keeps deleted objects in the file with action='delete' until upload: such an
    /// element is not part of the map. O(number of attributes).
    bool deleted() const noexcept;

    /// Value of the first tag `key` (a view of `tags`, valid until they change), or
    /// nullopt. O(number of tags).
    std::optional<std::string_view> tag(std::string_view key) const noexcept { return tags.find(key); }
    /// Sets (replaces or appends) tag `key`.
    void set_tag(std::string_view key, std::string_view value);
    /// Removes tag `key` (and its layout slot); returns whether it existed.
    bool remove_tag(std::string_view key);
    /// Value of attribute `name`, or nullptr.
    const std::string* attribute(std::string_view name) const noexcept;
};

struct Node : Element {
    double lat = 0.0;
    double lon = 0.0;
    /// False when lat/lon were missing, not numeric or out of range (a diagnostic says so).
    bool valid_coordinates = true;
};

struct Way : Element {
    std::vector<ElementId> nodes;  ///< nd refs in order (a closed way repeats the first)
    bool closed() const noexcept { return nodes.size() >= 2 && nodes.front() == nodes.back(); }
};

struct Member {
    ElementType type = ElementType::node;
    ElementId ref = 0;
    std::string role;
};

struct Relation : Element {
    std::vector<Member> members;
};

struct Bounds {
    double minlat = 0, minlon = 0, maxlat = 0, maxlon = 0;
};

/// The whole file. Element vectors keep file order; `layout` interleaves them with the
/// top-level comments and unknown elements (`extras`, which also hold `bounds` verbatim).
class Document {
public:
    struct Slot {
        enum class Kind : std::uint8_t { node, way, relation, extra };
        Kind kind;
        std::uint32_t index;
        TextIndex text = default_text;  ///< the text before this element
    };

    std::string source_name;                 ///< file name used in diagnostics
    std::string xml_version = "1.0";         ///< as declared (the writer writes 1.0)
    std::string encoding = "UTF-8";          ///< as declared (strings are UTF-8; so is the output)
    std::vector<Attribute> osm_attributes;   ///< attributes of the <osm> root, in order
    std::vector<Node> nodes;
    std::vector<Way> ways;
    std::vector<Relation> relations;
    std::vector<Extra> extras;               ///< top-level comments and unknown elements
    /// Top-level order as read; same rules as Element::layout (nodes, ways, relations,
    /// extras is the JOSM order for elements that no slot lists).
    std::vector<Slot> layout;
    std::optional<Bounds> bounds;            ///< parsed copy of <bounds>, if present (kept verbatim in extras)
    std::vector<Extra> prolog;               ///< comments / processing instructions before <osm>
    std::vector<Extra> epilog;               ///< … and after </osm>
    TextIndex closing_text = default_text;   ///< the text before </osm>
    TextIndex trailing_text = default_text;  ///< the whitespace after </osm> (default: a newline)
    RawTagIndex osm_start_tag = no_raw_tag;  ///< the <osm> start tag as written, when unusual
    /// Character data between elements where it differs from JOSM's layout (blank lines,
    /// other indentation), referred to by TextIndex i as texts[i - 1].
    std::vector<std::string> texts;
    std::vector<RawStartTag> raw_tags;       ///< unusual start tags (see RawStartTag)

    /// The text that `index` refers to, or nullptr for default_text (and out-of-range).
    const std::string* text(TextIndex index) const noexcept;
    /// Stores `text` (reusing an equal stored one) and returns its index. O(number of texts).
    TextIndex add_text(std::string_view text);

    /// Rebuilds the id → index maps; call after adding or removing elements. O(n).
    void reindex();
    /// For a document that is only read from now on (`osmag plan`, `table`: the area graph
    /// is built and nothing is written back): frees what only the lossless writer needs —
    /// every element's attribute texts, child layout, comments and unknown children, the
    /// document's layout, texts and unusual start tags — and keeps ids, tags, coordinates,
    /// nd refs and members. Written afterwards it comes out in JOSM's layout, without
    /// attributes other than id, lat and lon (root='true' among them: build the graph
    /// first). A third of a large map's document. O(elements).
    void drop_source_layout();
    /// First node / way / relation with this id, or nullptr. O(1) after reindex().
    const Node* find_node(ElementId id) const noexcept;
    const Way* find_way(ElementId id) const noexcept;
    const Relation* find_relation(ElementId id) const noexcept;
    std::optional<std::size_t> node_index(ElementId id) const noexcept;
    std::optional<std::size_t> way_index(ElementId id) const noexcept;

    /// Appends a node and returns its index; it is indexed for find_node when its id is new.
    /// No layout slot is added: the writer places it after the last node read (see
    /// `layout`), so nodes stay before ways. Amortised O(1).
    std::size_t add_node(Node node);
    std::size_t add_way(Way way);
    std::size_t add_relation(Relation relation);
    /// A negative id lower than every id in use by any element type (JOSM's convention for
    /// new objects) at the last reindex() / add_*(), and lower than every id it returned
    /// before; each call returns a new one. O(1) (O(n) on the first call).
    ElementId fresh_id();

private:
    std::unordered_map<ElementId, std::size_t> node_index_;
    std::unordered_map<ElementId, std::size_t> way_index_;
    std::unordered_map<ElementId, std::size_t> relation_index_;
    ElementId next_fresh_id_ = 0;  ///< 0: not computed yet
    void note_id(ElementId id) noexcept;
};

}  // namespace osmag::io
