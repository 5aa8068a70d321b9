// Stage 2 of the two-stage I/O: the osmAG interpretation of a raw Document. Areas (graph
// vertices) and passages (graph edges) with resolved references, the hierarchy forest,
// leaves, per-level indexes, the local frame and the floor elevation model.
// Building never throws on bad map content: every problem becomes a Diagnostic and the
// rest of the map still loads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "osmag/core/diagnostic.hpp"
#include "osmag/io/document.hpp"
#include "osmag/model/frame.hpp"
#include "osmag/model/levels.hpp"

namespace osmag {
class BinaryWriter;
class BinaryReader;
}  // namespace osmag

namespace osmag::model {

using AreaIndex = std::uint32_t;
using PassageIndex = std::uint32_t;
constexpr std::uint32_t no_index = 0xffffffffu;

enum class AreaType { room, corridor, stairs, elevator, structure, inner, unknown };

/// "room", "corridor", … ; "unknown" for unknown.
const char* to_string(AreaType type) noexcept;
/// Parses an `osmAG:areaType` value; unknown text (and absence) → AreaType::unknown.
AreaType parse_area_type(std::string_view text) noexcept;
/// Free space a robot moves through (room, corridor, inner, stairs, elevator, unknown).
bool is_free_space(AreaType type) noexcept;

/// How a reference was resolved: osmAG:parent / from / to (Reference, in the order tried)
/// or a user's reference (ElementMatches; way_ref is "way/N", only there).
enum class RefMethod { none, osmag_id, way_id, name, dangling, ambiguous, way_ref };
const char* to_string(RefMethod method) noexcept;

struct Reference {
    std::string text;                    ///< the tag value as written; empty when absent
    RefMethod method = RefMethod::none;  ///< none: no such tag
    AreaIndex target = no_index;         ///< the area referred to, when resolved
    std::vector<AreaIndex> candidates;   ///< the several matches of an ambiguous name
    bool resolved() const noexcept { return target != no_index; }
};

/// What a reference given by a user (a CLI option, Planner::block) names: the areas and
/// passages matched by the first method of AreaGraph::resolve_element's order that matches
/// anything. Several matches are the caller's to refuse ("ambiguous: 3 areas named X") or
/// to take all of.
struct ElementMatches {
    std::string text;                    ///< the reference as given
    /// way_ref, osmag_id, way_id or name; dangling when nothing matched; none for empty text.
    RefMethod method = RefMethod::none;
    std::vector<AreaIndex> areas;        ///< ascending
    std::vector<PassageIndex> passages;  ///< ascending
    std::size_t size() const noexcept { return areas.size() + passages.size(); }
    bool found() const noexcept { return size() > 0; }
    bool unique() const noexcept { return size() == 1; }
};

struct Area {
    AreaIndex index = no_index;
    std::size_t way = 0;            ///< index of the way in Document::ways
    io::ElementId way_id = 0;
    std::string osmag_id;           ///< value of `osmAG:id`, empty when absent
    std::string name;
    AreaType type = AreaType::unknown;
    std::string type_text;          ///< `osmAG:areaType` as written
    LevelSet levels;                ///< empty when `level` is absent or not parseable
    std::string level_text;         ///< `level` as written
    std::optional<double> height;   ///< `height` in metres, when present and numeric
    Reference parent_ref;
    AreaIndex parent = no_index;    ///< resolved parent (a cycle or self-parent is cut: no_index)
    std::vector<AreaIndex> children;
    /// Boundary node ids without the closing repeat (a closed way a,b,c,a → a,b,c).
    std::vector<io::ElementId> node_ids;
    /// The same vertices in the local frame; nodes with missing/invalid coordinates are
    /// left out (a diagnostic names them).
    std::vector<LocalPoint> polygon;
    bool closed = false;            ///< the way's first nd equals its last
    std::vector<PassageIndex> passages;  ///< passages whose from or to resolved to this area
    int line = 0;

    bool is_leaf() const noexcept { return children.empty(); }
    io::ElementRef ref() const noexcept { return {io::ElementType::way, way_id}; }
};

struct Passage {
    PassageIndex index = no_index;
    std::size_t way = 0;
    io::ElementId way_id = 0;
    std::string osmag_id;
    std::string name;
    std::vector<io::ElementId> node_ids;  ///< as in the way (a passage is an open line)
    std::vector<LocalPoint> points;
    Reference from;
    Reference to;
    LevelSet levels;
    std::string level_text;
    std::optional<double> height;
    int line = 0;

    io::ElementRef ref() const noexcept { return {io::ElementType::way, way_id}; }
    /// The other end of the passage, or no_index.
    AreaIndex other(AreaIndex area) const noexcept {
        return from.target == area ? to.target : (to.target == area ? from.target : no_index);
    }
};

struct BuildOptions {
    /// Origin of the local frame when the file has no root node.
    std::optional<GeoPoint> origin;
    /// Floor-to-floor height where no area of a level has a `height` tag.
    double default_floor_height = 3.0;
};

/// Counts of how references resolved (for `osmag info`).
struct ReferenceStats {
    std::size_t osmag_id = 0, way_id = 0, name = 0, dangling = 0, ambiguous = 0;
};

class GraphBuilder;

class AreaGraph {
public:
    /// Builds the model. O(n log n) in the number of elements. Problems with the map go to
    /// `diagnostics` with these codes (docs/model.md): model.no_root, model.root_missing,
    /// model.root_invalid, model.multiple_roots (warnings); reference.dangling,
    /// reference.ambiguous, hierarchy.parent_cycle, hierarchy.self_parent,
    /// level.unparseable, model.duplicate_osmag_id (errors); height.unparseable (warning).
    /// Missing nodes and bad coordinates are the reader's diagnostics, not repeated here.
    /// The document must outlive the graph only for `document()`; the document does not
    /// need reindex(): the graph keeps its own id maps.
    static AreaGraph build(const io::Document& document, Diagnostics& diagnostics,
                           const BuildOptions& options = {});

    const io::Document& document() const noexcept { return *document_; }
    const LocalFrame& frame() const noexcept { return frame_; }
    /// The root node used as origin, when the file has one.
    std::optional<io::ElementId> root_node() const noexcept { return root_node_; }

    const std::vector<Area>& areas() const noexcept { return areas_; }
    const std::vector<Passage>& passages() const noexcept { return passages_; }
    const Area& area(AreaIndex i) const { return areas_.at(i); }
    const Passage& passage(PassageIndex i) const { return passages_.at(i); }

    /// Areas without a (resolved) parent: the roots of the hierarchy forest.
    const std::vector<AreaIndex>& roots() const noexcept { return roots_; }
    /// Areas that are no other area's parent.
    const std::vector<AreaIndex>& leaves() const noexcept { return leaves_; }
    /// Longest root-to-leaf chain, counted in areas (a lone area has depth 1; 0 if no areas).
    std::size_t hierarchy_depth() const noexcept { return depth_; }
    /// Every level used by an area or a passage, ascending.
    const std::vector<double>& levels() const noexcept { return all_levels_; }
    /// Areas having `level` among their levels.
    const std::vector<AreaIndex>& areas_on_level(double level) const;

    std::optional<AreaIndex> find_area_by_way(io::ElementId way_id) const noexcept;
    std::optional<PassageIndex> find_passage_by_way(io::ElementId way_id) const noexcept;
    /// Areas / passages whose `osmAG:id` / `name` equals the text, ascending. O(1 + matches).
    std::vector<AreaIndex> find_areas_by_osmag_id(std::string_view id) const;
    std::vector<AreaIndex> find_areas_by_name(std::string_view name) const;
    std::vector<PassageIndex> find_passages_by_osmag_id(std::string_view id) const;
    std::vector<PassageIndex> find_passages_by_name(std::string_view name) const;

    const ReferenceStats& reference_stats() const noexcept { return reference_stats_; }

    /// Resolves a reference text as build() does for osmAG:parent/from/to, for an element
    /// on `referrer_levels`: (1) the `osmAG:id` of exactly one area (several → ambiguous);
    /// (2) the text is an integer and an area's way id; (3) a `name`: the unique area of
    /// that name sharing a level with the referrer, else the unique one in the file,
    /// else ambiguous (candidates listed) when several, dangling when none. Empty text →
    /// RefMethod::none. O(log n + number of areas with that name).
    Reference resolve(std::string_view text, const LevelSet& referrer_levels) const;

    /// Resolves a reference a user gives (`osmag plan --avoid`, Planner::block) to areas
    /// and passages: "way/N" (N an integer) is exactly the area or passage whose way id is
    /// N (RefMethod::way_ref); any other text goes through resolve()'s order, with passages
    /// as candidates too: (1) the `osmAG:id`, (2) the text is an integer and a way id,
    /// (3) the `name`. The first step that matches anything gives every element it
    /// matched; there is no level preference. O(1 + matches) (hash indexes).
    ElementMatches resolve_element(std::string_view text) const;

    /// Local position of node `id` (the first node of that id), or nullopt when the node
    /// is absent or its coordinates are invalid. O(1).
    std::optional<LocalPoint> node_point(io::ElementId id) const noexcept;

    /// Floor elevation in metres: level 0 at 0 m, each integer floor k adds the height of
    /// floor k (the most common `height` of its areas, else the default) going up; below 0
    /// likewise downwards; fractional levels are interpolated. Documented in docs/model.md.
    double elevation(double level) const;
    /// Floor-to-floor height used for integer floor `floor`.
    double floor_height(int floor) const;

    /// The passages and the node tables as a prepared planner file holds them apart from
    /// the rest of the graph, so that a loader can read them on a second thread.
    struct PassageTables {
        std::uint32_t areas = 0;  ///< the number of areas they were saved with
        std::vector<Passage> passages;
        std::vector<io::ElementId> node_ids;
        std::vector<LocalPoint> node_points;
        std::vector<bool> node_valid;
    };

    /// The graph as the prepared planner file holds it (planning/prepared.hpp), in two
    /// parts: save() everything but the passages and the node tables, save_passage_tables()
    /// those; not the document, which the caller stores (Area::way and Passage::way index
    /// its ways). O(size).
    void save(BinaryWriter& out) const;
    void save_passage_tables(BinaryWriter& out) const;
    /// Reads what save_passage_tables() wrote, for a document of `ways` ways. Every index
    /// is checked against its bound (ArchiveError). Thread-safe. O(size).
    static PassageTables read_passage_tables(BinaryReader& in, std::size_t ways);
    /// Reads what save() wrote, for `document` (its `ways` ways as when saved; it must
    /// outlive the graph; only its address is taken here, so another thread may still be
    /// reading its ways), then takes the other part from `passage_tables` (called once,
    /// when the rest is read: it may wait for another thread's read_passage_tables),
    /// checked against the rest. Every index is checked against its bound: a corrupt file
    /// throws ArchiveError. The id and name indexes are built when first used. O(size).
    static AreaGraph load(BinaryReader& in, const io::Document& document, std::size_t ways,
                          const std::function<PassageTables()>& passage_tables);

private:
    friend class GraphBuilder;

    const io::Document* document_ = nullptr;
    LocalFrame frame_;
    std::optional<io::ElementId> root_node_;
    std::vector<Area> areas_;
    std::vector<Passage> passages_;
    std::vector<AreaIndex> roots_, leaves_;
    std::size_t depth_ = 0;
    std::map<double, std::vector<AreaIndex>> by_level_;
    // The id and name indexes; a loaded graph builds them on first use (index_once_).
    mutable std::unordered_map<io::ElementId, AreaIndex> area_by_way_;
    mutable std::unordered_map<io::ElementId, PassageIndex> passage_by_way_;
    mutable std::unordered_multimap<std::string, AreaIndex> area_by_osmag_id_, area_by_name_;
    mutable std::unordered_multimap<std::string, PassageIndex> passage_by_osmag_id_, passage_by_name_;
    mutable std::unordered_map<io::ElementId, std::size_t> node_by_id_;
    std::unique_ptr<std::once_flag> index_once_;  ///< null: the indexes are built
    ReferenceStats reference_stats_;
    std::map<int, double> floor_heights_;
    double default_floor_height_ = 3.0;
    std::vector<double> all_levels_;
    /// Parallel to document().nodes; a loaded graph (load()) keeps them without the nodes.
    std::vector<LocalPoint> node_points_;
    std::vector<bool> node_valid_;
    std::vector<io::ElementId> node_ids_;   ///< only in a loaded graph, for save()

    void save_nodes(BinaryWriter& out) const;
    /// The indexes of a loaded graph, once, on first use (thread-safe).
    void ensure_indexes() const;
    void index_elements() const;
};

/// "3 areas named 'X' (way/-1, way/-2, way/-3)", "1 passage with osmAG:id 'D1' (way/-9)",
/// "no area or passage has the osmAG:id, way id or name 'X'": what `matches` holds, for
/// messages.
std::string describe(const AreaGraph& graph, const ElementMatches& matches);

}  // namespace osmag::model
