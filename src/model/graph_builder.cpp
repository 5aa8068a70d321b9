#include "graph_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <utility>

namespace osmag::model {

namespace {

const std::string* find_attribute(const io::Element& element, std::string_view name) noexcept {
    for (const auto& attribute : element.attributes) {
        if (attribute.name == name) return &attribute.value;
    }
    return nullptr;
}

std::string node_ref(io::ElementId id) { return io::ElementRef{io::ElementType::node, id}.str(); }

std::optional<Location> location_of(const std::vector<LocalPoint>& points, const std::string& level) {
    std::optional<Location> location;
    if (!points.empty()) location = Location{points.front().x, points.front().y, level};
    return location;
}

/// The nodes marked as root, by either mark (docs/model.md, "Root node").
struct RootMarks {
    const io::Node* by_attribute = nullptr;  ///< the first root='true' node
    const io::Node* by_name = nullptr;       ///< the first name=root node
    std::vector<const io::Node*> distinct;   ///< every marked node id once, in file order
};

}  // namespace

GraphBuilder::GraphBuilder(const io::Document& document, Diagnostics& diagnostics, const BuildOptions& options)
    : document_(document), file_(document.source_name), diagnostics_(diagnostics), options_(options) {
    graph_.document_ = &document;
    graph_.default_floor_height_ = options.default_floor_height;
}

AreaGraph GraphBuilder::build() {
    choose_origin();
    convert_nodes();
    read_elements();
    check_unique_osmag_ids();
    resolve_references();
    assign_parents();
    cut_parent_cycles();
    link_hierarchy();
    index_levels_and_heights();
    return std::move(graph_);
}

void GraphBuilder::report(Diagnostic diagnostic) { diagnostics_.add(std::move(diagnostic)); }

void GraphBuilder::choose_origin() {
    RootMarks marks;
    for (const auto& node : document_.nodes) {
        const std::string* flag = find_attribute(node, "root");
        const auto name = node.tag("name");
        const bool by_attribute = flag && *flag == "true";
        const bool by_name = name && *name == "root";
        if (!by_attribute && !by_name) continue;
        if (!node.valid_coordinates) {
            report(Diagnostic::warning("model.root_invalid", "root node " + node_ref(node.id) +
                                                                 " has no valid coordinates and is not used as origin")
                       .about(node_ref(node.id))
                       .in(file_, node.line));
            continue;
        }
        const bool seen = std::any_of(marks.distinct.begin(), marks.distinct.end(),
                                      [&](const io::Node* other) { return other->id == node.id; });
        if (!seen) marks.distinct.push_back(&node);
        if (by_attribute && !marks.by_attribute) marks.by_attribute = &node;
        if (by_name && !marks.by_name) marks.by_name = &node;
    }
    const io::Node* root = marks.by_attribute ? marks.by_attribute : marks.by_name;
    if (marks.distinct.size() > 1) {
        std::vector<std::string> elements;
        for (const auto* node : marks.distinct) elements.push_back(node_ref(node->id));
        report(Diagnostic::warning("model.multiple_roots", std::to_string(marks.distinct.size()) +
                                                               " nodes are marked as root; node/" +
                                                               std::to_string(root->id) + " is used as origin")
                   .about(std::move(elements))
                   .in(file_, marks.distinct[1]->line));
    }
    if (root) {
        graph_.root_node_ = root->id;
        graph_.frame_ = LocalFrame(root->lat, root->lon);
        return;
    }
    if (options_.origin) {
        graph_.frame_ = LocalFrame(options_.origin->lat, options_.origin->lon);
        report(Diagnostic::warning("model.root_missing",
                                   "the map has no root node (root='true' or name=root); the given origin is used")
                   .in(file_, 0));
        return;
    }
    const auto first = std::find_if(document_.nodes.begin(), document_.nodes.end(),
                                    [](const io::Node& node) { return node.valid_coordinates; });
    if (first == document_.nodes.end()) {
        report(Diagnostic::warning(
            "model.no_root", "the map has no root node and no node with valid coordinates; the origin is lat 0, lon 0")
                   .in(file_, 0));
        return;
    }
    graph_.frame_ = LocalFrame(first->lat, first->lon);
    report(Diagnostic::warning("model.no_root",
                               "the map has no root node (root='true' or name=root) and no origin was given; the "
                               "first node " + node_ref(first->id) + " is used as origin")
               .about(node_ref(first->id))
               .in(file_, first->line));
}

/// Every coordinate converted once.
void GraphBuilder::convert_nodes() {
    const std::size_t node_count = document_.nodes.size();
    graph_.node_points_.resize(node_count);
    graph_.node_valid_.assign(node_count, false);
    graph_.node_by_id_.reserve(node_count);
    for (std::size_t i = 0; i < node_count; ++i) {
        const io::Node& node = document_.nodes[i];
        graph_.node_by_id_.emplace(node.id, i);  // the first node of an id wins, as in io
        if (!node.valid_coordinates) continue;
        graph_.node_points_[i] = graph_.frame_.to_local(node.lat, node.lon);
        graph_.node_valid_[i] = true;
    }
}

std::vector<LocalPoint> GraphBuilder::points_of(const std::vector<io::ElementId>& ids) const {
    std::vector<LocalPoint> points;
    points.reserve(ids.size());
    for (const io::ElementId id : ids) {
        if (const auto point = graph_.node_point(id)) points.push_back(*point);
    }
    return points;
}

void GraphBuilder::read_elements() {
    // At most one entry per way in each index: no rehashing while they fill.
    const std::size_t ways = document_.ways.size();
    graph_.area_by_way_.reserve(ways);
    graph_.passage_by_way_.reserve(ways);
    graph_.area_by_osmag_id_.reserve(ways);
    graph_.area_by_name_.reserve(ways);
    graph_.passage_by_osmag_id_.reserve(ways);
    graph_.passage_by_name_.reserve(ways);
    for (std::size_t w = 0; w < document_.ways.size(); ++w) {
        const io::Way& way = document_.ways[w];
        const auto type = way.tag("osmAG:type");
        if (!type) continue;
        if (*type == "area") read_area(way, w);
        else if (*type == "passage") read_passage(way, w);
    }
    graph_.all_levels_.assign(used_levels_.begin(), used_levels_.end());
}

template <typename Element>
void GraphBuilder::read_common(Element& element, std::size_t position, const io::Way& way, std::size_t index,
                               const char* kind) {
    element.index = static_cast<std::uint32_t>(position);
    element.way = index;
    element.way_id = way.id;
    element.line = way.line;
    if (const auto v = way.tag("osmAG:id")) element.osmag_id = *v;
    if (const auto v = way.tag("name")) element.name = *v;
    read_levels(way, element.level_text, element.levels, kind);
    read_height(way, element.height, kind);
}

void GraphBuilder::read_area(const io::Way& way, std::size_t index) {
    Area area;
    read_common(area, graph_.areas_.size(), way, index, "area");
    if (const auto v = way.tag("osmAG:areaType")) {
        area.type_text = *v;
        area.type = parse_area_type(*v);
    }
    if (const auto v = way.tag("osmAG:parent")) area.parent_ref.text = *v;
    area.closed = way.closed();
    area.node_ids = way.nodes;
    if (area.closed) area.node_ids.pop_back();
    area.polygon = points_of(area.node_ids);
    graph_.area_by_way_.emplace(way.id, area.index);
    if (!area.osmag_id.empty()) graph_.area_by_osmag_id_.emplace(area.osmag_id, area.index);
    if (!area.name.empty()) graph_.area_by_name_.emplace(area.name, area.index);
    graph_.areas_.push_back(std::move(area));
}

void GraphBuilder::read_passage(const io::Way& way, std::size_t index) {
    Passage passage;
    read_common(passage, graph_.passages_.size(), way, index, "passage");
    if (const auto v = way.tag("osmAG:from")) passage.from.text = *v;
    if (const auto v = way.tag("osmAG:to")) passage.to.text = *v;
    passage.node_ids = way.nodes;
    passage.points = points_of(passage.node_ids);
    graph_.passage_by_way_.emplace(way.id, passage.index);
    if (!passage.osmag_id.empty()) graph_.passage_by_osmag_id_.emplace(passage.osmag_id, passage.index);
    if (!passage.name.empty()) graph_.passage_by_name_.emplace(passage.name, passage.index);
    graph_.passages_.push_back(std::move(passage));
}

void GraphBuilder::read_levels(const io::Way& way, std::string& level_text, LevelSet& levels, const char* kind) {
    const auto text = way.tag("level");
    if (!text) return;
    level_text = *text;
    if (auto parsed = LevelSet::parse(*text)) {
        levels = std::move(*parsed);
        used_levels_.insert(levels.values().begin(), levels.values().end());
        return;
    }
    report(Diagnostic::error("level.unparseable",
                             std::string(kind) + " " + way_ref(way.id) + " has level '" + std::string(*text) +
                                 "', which is not a level (expected e.g. 1, -1, 0.5, 1;2, 1-3); it is on no level")
               .about(way_ref(way.id))
               .in(file_, way.line));
}

void GraphBuilder::read_height(const io::Way& way, std::optional<double>& height, const char* kind) {
    const auto text = way.tag("height");
    if (!text) return;
    height = parse_height(*text);
    if (height) return;
    report(Diagnostic::warning("height.unparseable",
                               std::string(kind) + " " + way_ref(way.id) + " has height '" + std::string(*text) +
                                   "', which is not a positive number of metres; it is ignored")
               .about(way_ref(way.id))
               .in(file_, way.line));
}

/// osmAG:id must be unique for references to work (and for convert to write them).
void GraphBuilder::check_unique_osmag_ids() {
    std::unordered_map<std::string, std::vector<io::ElementId>> owners;
    std::vector<std::string> order;
    const auto note = [&](const std::string& id, io::ElementId way_id) {
        if (id.empty()) return;
        auto& list = owners[id];
        if (list.empty()) order.push_back(id);
        list.push_back(way_id);
    };
    for (const auto& area : graph_.areas_) note(area.osmag_id, area.way_id);
    for (const auto& passage : graph_.passages_) note(passage.osmag_id, passage.way_id);
    for (const auto& id : order) {
        const auto& list = owners[id];
        if (list.size() < 2) continue;
        std::vector<std::string> elements;
        for (const auto way_id : list) elements.push_back(way_ref(way_id));
        // The line of the first way in the file with the first owner's id (rare: a scan).
        const auto first = std::find_if(document_.ways.begin(), document_.ways.end(),
                                        [&](const io::Way& way) { return way.id == list.front(); });
        report(Diagnostic::error("model.duplicate_osmag_id", "osmAG:id '" + id + "' is used by " +
                                                                 std::to_string(list.size()) +
                                                                 " ways; references to it are ambiguous")
                   .about(std::move(elements))
                   .in(file_, (first == document_.ways.end() ? document_.ways.front() : *first).line));
    }
}

void GraphBuilder::resolve_references() {
    for (auto& area : graph_.areas_) {
        resolve_into(area.parent_ref, area.levels,
                     {"osmAG:parent", "area", area.way_id, area.line, location_of(area.polygon, area.level_text)});
    }
    for (auto& passage : graph_.passages_) {
        const Referrer from{"osmAG:from", "passage", passage.way_id, passage.line,
                            location_of(passage.points, passage.level_text)};
        resolve_into(passage.from, passage.levels, from);
        Referrer to = from;
        to.key = "osmAG:to";
        resolve_into(passage.to, passage.levels, to);
        for (const AreaIndex end : {passage.from.target, passage.to.target}) {
            if (end == no_index) continue;
            auto& list = graph_.areas_[end].passages;
            if (list.empty() || list.back() != passage.index) list.push_back(passage.index);
        }
    }
}

void GraphBuilder::resolve_into(Reference& reference, const LevelSet& levels, const Referrer& referrer) {
    if (reference.text.empty()) return;
    const std::string text = std::move(reference.text);
    reference = graph_.resolve(text, levels);
    ReferenceStats& stats = graph_.reference_stats_;
    switch (reference.method) {
        case RefMethod::osmag_id: ++stats.osmag_id; break;
        case RefMethod::way_id: ++stats.way_id; break;
        case RefMethod::name: ++stats.name; break;
        case RefMethod::dangling: ++stats.dangling; break;
        case RefMethod::ambiguous: ++stats.ambiguous; break;
        case RefMethod::none:
        case RefMethod::way_ref: break;  // resolve() gives way_ref only to user references
    }
    report_unresolved(reference, referrer);
}

void GraphBuilder::report_unresolved(const Reference& reference, const Referrer& referrer) {
    if (reference.method != RefMethod::dangling && reference.method != RefMethod::ambiguous) return;
    const std::string self = way_ref(referrer.way_id);
    const std::string what = std::string(referrer.key) + " '" + reference.text + "' of " + referrer.kind + " " + self;
    if (reference.method == RefMethod::dangling) {
        report(Diagnostic::error("reference.dangling", what + " names no area (no osmAG:id, way id or name matches)")
                   .about(self)
                   .in(file_, referrer.line)
                   .at(referrer.location));
    } else {
        std::vector<std::string> elements{self};
        std::string names;
        for (const AreaIndex candidate : reference.candidates) {
            elements.push_back(way_ref(graph_.areas_[candidate].way_id));
            names += (names.empty() ? "" : ", ") + elements.back();
        }
        const bool by_id = graph_.areas_[reference.candidates.front()].osmag_id == reference.text;
        report(Diagnostic::error("reference.ambiguous",
                                 what + (by_id ? " is the osmAG:id of " : " is the name of ") +
                                     std::to_string(reference.candidates.size()) + " areas (" + names + ")" +
                                     (by_id ? "" : "; none of them is the only one on the referrer's level"))
                   .about(std::move(elements))
                   .in(file_, referrer.line)
                   .at(referrer.location));
    }
}

void GraphBuilder::assign_parents() {
    for (auto& area : graph_.areas_) {
        if (!area.parent_ref.resolved()) continue;
        if (area.parent_ref.target == area.index) {
            report(Diagnostic::error("hierarchy.self_parent", "area " + way_ref(area.way_id) +
                                                                  " names itself as its parent ('" +
                                                                  area.parent_ref.text + "'); it is treated as a root")
                       .about(way_ref(area.way_id))
                       .in(file_, area.line)
                       .at(location_of(area.polygon, area.level_text)));
            continue;
        }
        area.parent = area.parent_ref.target;
    }
}

/// Walks each parent chain once (0 = unvisited, 1 = on the current chain, 2 = done).
void GraphBuilder::cut_parent_cycles() {
    const std::size_t area_count = graph_.areas_.size();
    std::vector<std::uint8_t> state(area_count, 0);
    std::vector<AreaIndex> chain;
    for (AreaIndex start = 0; start < area_count; ++start) {
        if (state[start]) continue;
        chain.clear();
        AreaIndex current = start;
        while (current != no_index && state[current] == 0) {
            state[current] = 1;
            chain.push_back(current);
            current = graph_.areas_[current].parent;
        }
        if (current != no_index && state[current] == 1) cut_cycle(chain, current);
        for (const AreaIndex member : chain) state[member] = 2;
    }
}

/// A cycle: the chain from `entry` to its end. Cuts the link of the area that comes first
/// in the file, so the result does not depend on where the walk started.
void GraphBuilder::cut_cycle(const std::vector<AreaIndex>& chain, AreaIndex entry) {
    const auto begin = std::find(chain.begin(), chain.end(), entry);
    std::vector<AreaIndex> cycle(begin, chain.end());
    const auto first = std::min_element(cycle.begin(), cycle.end());
    std::rotate(cycle.begin(), first, cycle.end());
    std::vector<std::string> elements;
    std::string path;
    for (const AreaIndex member : cycle) {
        elements.push_back(way_ref(graph_.areas_[member].way_id));
        path += elements.back() + " -> ";
    }
    path += elements.front();
    Area& cut = graph_.areas_[cycle.front()];
    report(Diagnostic::error("hierarchy.parent_cycle", "osmAG:parent links form a cycle (" + path +
                                                           "); the parent of " + way_ref(cut.way_id) + " is ignored")
               .about(std::move(elements))
               .in(file_, cut.line)
               .at(location_of(cut.polygon, cut.level_text)));
    cut.parent = no_index;
}

/// Children, roots, leaves and depth from the parents left after the cuts.
void GraphBuilder::link_hierarchy() {
    for (const auto& area : graph_.areas_) {
        if (area.parent == no_index) {
            graph_.roots_.push_back(area.index);
        } else {
            graph_.areas_[area.parent].children.push_back(area.index);
        }
    }
    for (const auto& area : graph_.areas_) {
        if (area.children.empty()) graph_.leaves_.push_back(area.index);
    }
    std::vector<std::pair<AreaIndex, std::size_t>> stack;
    for (const AreaIndex root_area : graph_.roots_) stack.emplace_back(root_area, 1);
    while (!stack.empty()) {
        const auto [index, depth] = stack.back();
        stack.pop_back();
        graph_.depth_ = std::max(graph_.depth_, depth);
        for (const AreaIndex child : graph_.areas_[index].children) stack.emplace_back(child, depth + 1);
    }
}

void GraphBuilder::index_levels_and_heights() {
    std::map<int, std::map<double, std::size_t>> heights_by_floor;
    for (const auto& area : graph_.areas_) {
        for (const double level : area.levels.values()) {
            graph_.by_level_[level].push_back(area.index);
            if (area.height && level == std::floor(level) && std::abs(level) < 1e9) {
                ++heights_by_floor[static_cast<int>(level)][*area.height];
            }
        }
    }
    for (const auto& [floor, counts] : heights_by_floor) {
        // The most common height; std::map iterates ascending, so ties keep the smaller.
        double best = 0;
        std::size_t best_count = 0;
        for (const auto& [height, count] : counts) {
            if (count > best_count) {
                best = height;
                best_count = count;
            }
        }
        graph_.floor_heights_[floor] = best;
    }
}

}  // namespace osmag::model
