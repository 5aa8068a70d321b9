// Several maps as one document (`osmag merge`, docs/merge.md), first stage: every element
// of every input kept, ids renumbered only where they collide, references rewritten so
// that each input's resolved references still name the same areas, osmAG:id and name
// collisions made unique, one root; then node consolidation (consolidate_nodes), which
// snaps the pieces' shared walls together.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "osmag/io/document.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/passages/suggest.hpp"

namespace osmag::merge {

struct MergeInput {
    std::string name;                      ///< for the report (a file name)
    const io::Document* document = nullptr;
    const model::AreaGraph* graph = nullptr;  ///< built from `document`
};

struct MergeReport {
    /// Elements that two inputs have with the same id and the same content (a node at the
    /// same position with the same tags, a way with the same nodes and tags, a relation
    /// with the same members and tags): one element, as when the pieces were cut from one
    /// map.
    std::size_t shared_nodes = 0, shared_ways = 0, shared_relations = 0;
    /// Elements whose id an earlier input uses for other content: given fresh ids.
    std::size_t renumbered_nodes = 0, renumbered_ways = 0, renumbered_relations = 0;
    std::size_t references_rewritten = 0;
    /// One line per value changed: "INPUT: way/ID osmAG:id 'OLD' → 'NEW'", the same for names, and
    /// "INPUT: node/ID is no longer a root".
    std::vector<std::string> changes;
    std::size_t roots_demoted = 0;  ///< root nodes of later inputs, no longer roots
};

struct MergeResult {
    io::Document document;
    MergeReport report;
    /// Per node and per way of `document`: the input it came from (a shared element: the
    /// first input that has it).
    std::vector<std::size_t> node_input, way_input;
};

/// Merges the inputs in order: the first is copied as it is (its layout, comments and
/// root kept); each later one is added element by element. A later element whose id is
/// taken: the same content is one element, other content gets a fresh id below every id
/// of every input (nd refs and relation members follow). A later area or passage whose
/// `osmAG:id` is taken gets "ID-2" (or -3 …); a later area whose name an earlier area on
/// one of its levels has gets "NAME (2)" …; each resolved `osmAG:parent`, `osmAG:from`,
/// `osmAG:to` of a later input is rewritten, in the way it was written (osmAG:id, way id or
/// name), to its target's new value; unresolved ones stay as written. A later input's root
/// node that is not shared loses root='true' and name=root. Top-level comments are
/// appended; a later `bounds` is dropped. O(total elements · log).
MergeResult merge_documents(const std::vector<MergeInput>& inputs);

struct SnapOptions {
    double snap_m = 0.05;  ///< nodes of different inputs this close become one; 0: none
};

struct SnapReport {
    std::size_t merged = 0;    ///< nodes replaced by an earlier input's node
    std::size_t inserted = 0;  ///< nodes inserted into another input's wall
    std::size_t refused = 0;   ///< snaps refused (a ring not simple, a door closed or split, an overlap)
    std::vector<std::string> refusals;  ///< "node/ID: why", one per refusal
};

/// Node consolidation across inputs, on `result` from merge_documents, in place: only
/// untagged nodes of osmAG areas and passages, only between nodes whose levels meet (or
/// that both have none), never within one input. First, each node of a later input goes
/// to the nearest node of an earlier input within snap_m. Then each node lying within
/// snap_m of a wall of another input's area, strictly between two of its nodes, is
/// inserted into that wall. A snap is refused when it would leave a ring that is not
/// simple (geometry::is_simple), an area with fewer than 3 nodes or a passage with fewer
/// than 2, when it would make an area overlap another on a level they share that it did
/// not overlap before (exact geometry::relate), or when the wall piece is a door (an edge
/// of a passage), which a node inside would split. No node moves; a wall moves by at most
/// snap_m. O(n · k) for n nodes and k nodes or wall pieces within snap_m of one, plus the
/// overlap checks: O(na · nb) per changed area and neighbour.
SnapReport consolidate_nodes(MergeResult& result, const SnapOptions& options = {});

struct StitchReport {
    /// The passages added, in the suggestion's terms (areas as indices of `graph`).
    passages::SuggestReport suggested;
    /// The merged document's area graph, built before the passages were added: what the
    /// area indices of `suggested` refer to.
    std::unique_ptr<model::AreaGraph> graph;
    Diagnostics build_diagnostics;
};

/// `osmag merge --stitch`: where leaf areas of different inputs share a wall with no
/// passage (after consolidate_nodes), adds the passage `osmag passages --suggest` would
/// (passages::suggest_passages with `options`, restricted to pairs from different
/// inputs): on the wall's longest straight segment, tagged osmAG:suggested=yes. Extends
/// result.way_input and node_input for what it adds (the input of the pair's first area).
/// O(suggest_passages).
StitchReport stitch_seams(MergeResult& result, passages::SuggestOptions options = {});

struct BuildingReport {
    io::ElementId way_id = 0;         ///< the new structure area
    std::string osmag_id;             ///< its osmAG:id: the name, made unique like merge's
    std::vector<io::ElementId> floors;  ///< the floor structure areas (way ids) put under it
};

/// `osmag merge --building NAME`: one new structure area over the floors. The floors are
/// the structure areas with a level and no `osmAG:parent`; the building's outline is the
/// convex hull of their vertices (CGAL, exact predicates; its nodes are the floors' own,
/// none created), counter-clockwise, with name NAME, osmAG:id NAME (NAME-2 … when taken),
/// level = every floor's level; each floor gets osmAG:parent = that osmAG:id. `graph`
/// must describe `document`. Throws std::invalid_argument when there is no such floor or
/// the hull is degenerate (all vertices on one line). O(v log v) in the floors' vertices.
BuildingReport add_building(io::Document& document, const model::AreaGraph& graph, const std::string& name);

/// The piece of `document` on one level, as one person would draw it: the ways whose
/// `level` contains it or that have none (structures, ordinary OSM ways), the nodes they
/// use, every tagged node (the root) and every node no way uses, all relations and
/// comments. Merging the pieces of every level gives the map back. O(elements · log).
io::Document extract_level(const io::Document& document, double level);

/// A map cut in two along its hierarchy, as two people would draw a building and the rest:
/// first the areas `tops` (a building's outline, or its floors when the outline is
/// missing) with all their descendants and the passages with an end among them, then
/// every other way (those passages included, so both sides keep them). Each piece has
/// the nodes its ways use, every tagged node and every node no way uses, all relations
/// and comments; merged, they give the map back. `graph` must describe `document`.
/// O(elements · log).
std::pair<io::Document, io::Document> split_subtrees(const io::Document& document, const model::AreaGraph& graph,
                                                     const std::vector<model::AreaIndex>& tops);

}  // namespace osmag::merge
