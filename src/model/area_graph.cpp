#include "osmag/model/area_graph.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <utility>

namespace osmag::model {

const char* to_string(AreaType type) noexcept {
    switch (type) {
        case AreaType::room: return "room";
        case AreaType::corridor: return "corridor";
        case AreaType::stairs: return "stairs";
        case AreaType::elevator: return "elevator";
        case AreaType::structure: return "structure";
        case AreaType::inner: return "inner";
        case AreaType::unknown: return "unknown";
    }
    return "unknown";
}

AreaType parse_area_type(std::string_view text) noexcept {
    if (text == "room") return AreaType::room;
    if (text == "corridor") return AreaType::corridor;
    if (text == "stairs") return AreaType::stairs;
    if (text == "elevator") return AreaType::elevator;
    if (text == "structure") return AreaType::structure;
    if (text == "inner") return AreaType::inner;
    return AreaType::unknown;
}

bool is_free_space(AreaType type) noexcept { return type != AreaType::structure; }

const char* to_string(RefMethod method) noexcept {
    switch (method) {
        case RefMethod::none: return "none";
        case RefMethod::osmag_id: return "osmag_id";
        case RefMethod::way_id: return "way_id";
        case RefMethod::name: return "name";
        case RefMethod::dangling: return "dangling";
        case RefMethod::ambiguous: return "ambiguous";
    }
    return "none";
}

namespace {

const std::string* find_tag(const io::Element& element, std::string_view key) noexcept {
    for (const auto& tag : element.tags) {
        if (tag.key == key) return &tag.value;
    }
    return nullptr;
}

const std::string* find_attribute(const io::Element& element, std::string_view name) noexcept {
    for (const auto& attribute : element.attributes) {
        if (attribute.name == name) return &attribute.value;
    }
    return nullptr;
}

std::optional<io::ElementId> parse_element_id(std::string_view text) noexcept {
    if (text.empty()) return std::nullopt;
    io::ElementId id = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), id);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return id;
}

std::string way_ref(io::ElementId id) { return io::ElementRef{io::ElementType::way, id}.str(); }

/// Collects the distinct values of a multimap key, in the order of the areas.
std::vector<AreaIndex> lookup(const std::unordered_multimap<std::string, AreaIndex>& map, std::string_view key) {
    std::vector<AreaIndex> found;
    const auto [first, last] = map.equal_range(std::string(key));
    for (auto it = first; it != last; ++it) found.push_back(it->second);
    std::sort(found.begin(), found.end());
    return found;
}

struct Referrer {
    const char* key;          ///< "osmAG:parent", "osmAG:from", "osmAG:to"
    const char* kind;         ///< "area", "passage"
    io::ElementId way_id;
    int line;
    std::optional<Location> location;
};

}  // namespace

Reference AreaGraph::resolve(std::string_view text, const LevelSet& referrer_levels) const {
    Reference reference;
    reference.text = std::string(text);
    if (text.empty()) return reference;

    auto by_id = lookup(area_by_osmag_id_, text);
    if (by_id.size() == 1) {
        reference.method = RefMethod::osmag_id;
        reference.target = by_id.front();
        return reference;
    }
    if (by_id.size() > 1) {
        reference.method = RefMethod::ambiguous;
        reference.candidates = std::move(by_id);
        return reference;
    }

    if (const auto way_id = parse_element_id(text)) {
        if (const auto area = find_area_by_way(*way_id)) {
            reference.method = RefMethod::way_id;
            reference.target = *area;
            return reference;
        }
    }

    auto by_name = lookup(area_by_name_, text);
    if (by_name.empty()) {
        reference.method = RefMethod::dangling;
        return reference;
    }
    if (by_name.size() == 1) {
        reference.method = RefMethod::name;
        reference.target = by_name.front();
        return reference;
    }
    std::vector<AreaIndex> same_level;
    for (const AreaIndex candidate : by_name) {
        if (areas_[candidate].levels.intersects(referrer_levels)) same_level.push_back(candidate);
    }
    if (same_level.size() == 1) {
        reference.method = RefMethod::name;
        reference.target = same_level.front();
        return reference;
    }
    reference.method = RefMethod::ambiguous;
    reference.candidates = std::move(by_name);
    return reference;
}

std::optional<LocalPoint> AreaGraph::node_point(io::ElementId id) const noexcept {
    const auto it = node_by_id_.find(id);
    if (it == node_by_id_.end() || !node_valid_[it->second]) return std::nullopt;
    return node_points_[it->second];
}

std::optional<AreaIndex> AreaGraph::find_area_by_way(io::ElementId way_id) const noexcept {
    const auto it = area_by_way_.find(way_id);
    if (it == area_by_way_.end()) return std::nullopt;
    return it->second;
}

std::optional<PassageIndex> AreaGraph::find_passage_by_way(io::ElementId way_id) const noexcept {
    const auto it = passage_by_way_.find(way_id);
    if (it == passage_by_way_.end()) return std::nullopt;
    return it->second;
}

std::vector<AreaIndex> AreaGraph::find_areas_by_osmag_id(std::string_view id) const {
    return lookup(area_by_osmag_id_, id);
}

std::vector<AreaIndex> AreaGraph::find_areas_by_name(std::string_view name) const {
    return lookup(area_by_name_, name);
}

const std::vector<AreaIndex>& AreaGraph::areas_on_level(double level) const {
    static const std::vector<AreaIndex> none;
    const auto it = by_level_.find(level == 0 ? 0.0 : level);
    return it == by_level_.end() ? none : it->second;
}

double AreaGraph::floor_height(int floor) const {
    const auto it = floor_heights_.find(floor);
    return it == floor_heights_.end() ? default_floor_height_ : it->second;
}

double AreaGraph::elevation(double level) const {
    if (!std::isfinite(level)) return level;
    const double lower = std::floor(level);
    const int floor = static_cast<int>(std::clamp(lower, -1e9, 1e9));
    // elevation(k) = k · default + Σ (height - default) over the floors with a height:
    // O(number of such floors) for any k.
    double elevation_of_floor = floor * default_floor_height_;
    for (const auto& [k, height] : floor_heights_) {
        if (floor >= 0 && k >= 0 && k < floor) elevation_of_floor += height - default_floor_height_;
        if (floor < 0 && k >= floor && k < 0) elevation_of_floor -= height - default_floor_height_;
    }
    return elevation_of_floor + (level - lower) * floor_height(floor);
}

AreaGraph AreaGraph::build(const io::Document& document, Diagnostics& diagnostics, const BuildOptions& options) {
    AreaGraph graph;
    graph.document_ = &document;
    graph.default_floor_height_ = options.default_floor_height;
    const std::string& file = document.source_name;

    const auto add = [&](std::string code, Severity severity, std::string message,
                         std::vector<std::string> elements, int line,
                         std::optional<Location> location = std::nullopt) {
        Diagnostic d;
        d.code = std::move(code);
        d.severity = severity;
        d.message = std::move(message);
        d.elements = std::move(elements);
        d.file = file;
        d.line = line;
        d.location = std::move(location);
        diagnostics.add(std::move(d));
    };

    // --- Root node and frame -------------------------------------------------------------
    const io::Node* root = nullptr;
    const io::Node* name_root = nullptr;
    std::vector<const io::Node*> marked;
    for (const auto& node : document.nodes) {
        const std::string* flag = find_attribute(node, "root");
        const std::string* name = find_tag(node, "name");
        const bool by_attribute = flag && *flag == "true";
        const bool by_name = name && *name == "root";
        if (!by_attribute && !by_name) continue;
        if (!node.valid_coordinates) {
            add("model.root_invalid", Severity::warning,
                "root node " + io::ElementRef{io::ElementType::node, node.id}.str() +
                    " has no valid coordinates and is not used as origin",
                {io::ElementRef{io::ElementType::node, node.id}.str()}, node.line);
            continue;
        }
        const bool seen = std::any_of(marked.begin(), marked.end(),
                                      [&](const io::Node* other) { return other->id == node.id; });
        if (!seen) marked.push_back(&node);
        if (by_attribute && !root) root = &node;
        if (by_name && !name_root) name_root = &node;
    }
    if (!root) root = name_root;
    if (marked.size() > 1) {
        std::vector<std::string> elements;
        for (const auto* node : marked) elements.push_back(io::ElementRef{io::ElementType::node, node->id}.str());
        add("model.multiple_roots", Severity::warning,
            std::to_string(marked.size()) + " nodes are marked as root; node/" + std::to_string(root->id) +
                " is used as origin",
            std::move(elements), marked[1]->line);
    }
    if (root) {
        graph.root_node_ = root->id;
        graph.frame_ = LocalFrame(root->lat, root->lon);
    } else if (options.origin) {
        graph.frame_ = LocalFrame(options.origin->lat, options.origin->lon);
        add("model.root_missing", Severity::warning,
            "the map has no root node (root='true' or name=root); the given origin is used", {}, 0);
    } else {
        const auto first = std::find_if(document.nodes.begin(), document.nodes.end(),
                                        [](const io::Node& node) { return node.valid_coordinates; });
        if (first != document.nodes.end()) {
            graph.frame_ = LocalFrame(first->lat, first->lon);
            add("model.no_root", Severity::warning,
                "the map has no root node (root='true' or name=root) and no origin was given; the first node " +
                    io::ElementRef{io::ElementType::node, first->id}.str() + " is used as origin",
                {io::ElementRef{io::ElementType::node, first->id}.str()}, first->line);
        } else {
            add("model.no_root", Severity::warning,
                "the map has no root node and no node with valid coordinates; the origin is lat 0, lon 0", {}, 0);
        }
    }

    // --- Nodes: every coordinate converted once --------------------------------------------
    const std::size_t node_count = document.nodes.size();
    graph.node_points_.resize(node_count);
    graph.node_valid_.assign(node_count, false);
    graph.node_by_id_.reserve(node_count);
    for (std::size_t i = 0; i < node_count; ++i) {
        const io::Node& node = document.nodes[i];
        graph.node_by_id_.emplace(node.id, i);  // the first node of an id wins, as in io
        if (!node.valid_coordinates) continue;
        graph.node_points_[i] = graph.frame_.to_local(node.lat, node.lon);
        graph.node_valid_[i] = true;
    }
    const auto points_of = [&graph](const std::vector<io::ElementId>& ids) {
        std::vector<LocalPoint> points;
        points.reserve(ids.size());
        for (const io::ElementId id : ids) {
            if (const auto point = graph.node_point(id)) points.push_back(*point);
        }
        return points;
    };

    // --- Areas and passages ------------------------------------------------------------------
    std::set<double> used_levels;
    const auto read_levels = [&](const io::Way& way, std::string& level_text, LevelSet& levels, const char* kind) {
        const std::string* text = find_tag(way, "level");
        if (!text) return;
        level_text = *text;
        if (auto parsed = LevelSet::parse(*text)) {
            levels = std::move(*parsed);
            used_levels.insert(levels.values().begin(), levels.values().end());
        } else {
            add("level.unparseable", Severity::error,
                std::string(kind) + " " + way_ref(way.id) + " has level '" + *text +
                    "', which is not a level (expected e.g. 1, -1, 0.5, 1;2, 1-3); it is on no level",
                {way_ref(way.id)}, way.line);
        }
    };
    const auto read_height = [&](const io::Way& way, std::optional<double>& height, const char* kind) {
        const std::string* text = find_tag(way, "height");
        if (!text) return;
        height = parse_height(*text);
        if (!height) {
            add("height.unparseable", Severity::warning,
                std::string(kind) + " " + way_ref(way.id) + " has height '" + *text +
                    "', which is not a positive number of metres; it is ignored",
                {way_ref(way.id)}, way.line);
        }
    };

    for (std::size_t w = 0; w < document.ways.size(); ++w) {
        const io::Way& way = document.ways[w];
        const std::string* type = find_tag(way, "osmAG:type");
        if (!type) continue;
        if (*type == "area") {
            Area area;
            area.index = static_cast<AreaIndex>(graph.areas_.size());
            area.way = w;
            area.way_id = way.id;
            area.line = way.line;
            if (const auto* v = find_tag(way, "osmAG:id")) area.osmag_id = *v;
            if (const auto* v = find_tag(way, "name")) area.name = *v;
            if (const auto* v = find_tag(way, "osmAG:areaType")) {
                area.type_text = *v;
                area.type = parse_area_type(*v);
            }
            read_levels(way, area.level_text, area.levels, "area");
            read_height(way, area.height, "area");
            if (const auto* v = find_tag(way, "osmAG:parent")) area.parent_ref.text = *v;
            area.closed = way.closed();
            area.node_ids = way.nodes;
            if (area.closed) area.node_ids.pop_back();
            area.polygon = points_of(area.node_ids);
            graph.area_by_way_.emplace(way.id, area.index);
            if (!area.osmag_id.empty()) graph.area_by_osmag_id_.emplace(area.osmag_id, area.index);
            if (!area.name.empty()) graph.area_by_name_.emplace(area.name, area.index);
            graph.areas_.push_back(std::move(area));
        } else if (*type == "passage") {
            Passage passage;
            passage.index = static_cast<PassageIndex>(graph.passages_.size());
            passage.way = w;
            passage.way_id = way.id;
            passage.line = way.line;
            if (const auto* v = find_tag(way, "osmAG:id")) passage.osmag_id = *v;
            if (const auto* v = find_tag(way, "name")) passage.name = *v;
            read_levels(way, passage.level_text, passage.levels, "passage");
            read_height(way, passage.height, "passage");
            if (const auto* v = find_tag(way, "osmAG:from")) passage.from.text = *v;
            if (const auto* v = find_tag(way, "osmAG:to")) passage.to.text = *v;
            passage.node_ids = way.nodes;
            passage.points = points_of(passage.node_ids);
            graph.passage_by_way_.emplace(way.id, passage.index);
            graph.passages_.push_back(std::move(passage));
        }
    }
    graph.all_levels_.assign(used_levels.begin(), used_levels.end());

    // osmAG:id must be unique for references to work (and for convert to write them).
    {
        std::unordered_map<std::string, std::vector<io::ElementId>> owners;
        std::vector<std::string> order;
        const auto note = [&](const std::string& id, io::ElementId way_id) {
            if (id.empty()) return;
            auto& list = owners[id];
            if (list.empty()) order.push_back(id);
            list.push_back(way_id);
        };
        for (const auto& area : graph.areas_) note(area.osmag_id, area.way_id);
        for (const auto& passage : graph.passages_) note(passage.osmag_id, passage.way_id);
        for (const auto& id : order) {
            const auto& list = owners[id];
            if (list.size() < 2) continue;
            std::vector<std::string> elements;
            for (const auto way_id : list) elements.push_back(way_ref(way_id));
            const io::Way* first = &document.ways[0];
            for (const auto& way : document.ways) {
                if (way.id == list.front()) {
                    first = &way;
                    break;
                }
            }
            add("model.duplicate_osmag_id", Severity::error,
                "osmAG:id '" + id + "' is used by " + std::to_string(list.size()) +
                    " ways; references to it are ambiguous",
                std::move(elements), first->line);
        }
    }

    // --- References -------------------------------------------------------------------------
    const auto location_of = [](const std::vector<LocalPoint>& points, const std::string& level) {
        std::optional<Location> location;
        if (!points.empty()) location = Location{points.front().x, points.front().y, level};
        return location;
    };
    const auto resolve_into = [&](Reference& reference, const LevelSet& levels, const Referrer& referrer) {
        if (reference.text.empty()) return;
        std::string text = std::move(reference.text);
        reference = graph.resolve(text, levels);
        ReferenceStats& stats = graph.reference_stats_;
        switch (reference.method) {
            case RefMethod::osmag_id: ++stats.osmag_id; break;
            case RefMethod::way_id: ++stats.way_id; break;
            case RefMethod::name: ++stats.name; break;
            case RefMethod::dangling: ++stats.dangling; break;
            case RefMethod::ambiguous: ++stats.ambiguous; break;
            case RefMethod::none: break;
        }
        const std::string self = way_ref(referrer.way_id);
        if (reference.method == RefMethod::dangling) {
            add("reference.dangling", Severity::error,
                std::string(referrer.key) + " '" + reference.text + "' of " + referrer.kind + " " + self +
                    " names no area (no osmAG:id, way id or name matches)",
                {self}, referrer.line, referrer.location);
        } else if (reference.method == RefMethod::ambiguous) {
            std::vector<std::string> elements{self};
            std::string names;
            for (const AreaIndex candidate : reference.candidates) {
                elements.push_back(way_ref(graph.areas_[candidate].way_id));
                names += (names.empty() ? "" : ", ") + elements.back();
            }
            const bool by_id = graph.areas_[reference.candidates.front()].osmag_id == reference.text;
            add("reference.ambiguous", Severity::error,
                std::string(referrer.key) + " '" + reference.text + "' of " + referrer.kind + " " + self +
                    (by_id ? " is the osmAG:id of " : " is the name of ") +
                    std::to_string(reference.candidates.size()) + " areas (" + names + ")" +
                    (by_id ? "" : "; none of them is the only one on the referrer's level"),
                std::move(elements), referrer.line, referrer.location);
        }
    };
    for (auto& area : graph.areas_) {
        resolve_into(area.parent_ref, area.levels,
                     {"osmAG:parent", "area", area.way_id, area.line, location_of(area.polygon, area.level_text)});
    }
    for (auto& passage : graph.passages_) {
        const Referrer base{"osmAG:from", "passage", passage.way_id, passage.line,
                            location_of(passage.points, passage.level_text)};
        resolve_into(passage.from, passage.levels, base);
        Referrer to = base;
        to.key = "osmAG:to";
        resolve_into(passage.to, passage.levels, to);
        for (const AreaIndex end : {passage.from.target, passage.to.target}) {
            if (end == no_index) continue;
            auto& list = graph.areas_[end].passages;
            if (list.empty() || list.back() != passage.index) list.push_back(passage.index);
        }
    }

    // --- Hierarchy: parents, cycles cut, children, roots, leaves, depth ----------------------
    const std::size_t area_count = graph.areas_.size();
    for (auto& area : graph.areas_) {
        if (!area.parent_ref.resolved()) continue;
        if (area.parent_ref.target == area.index) {
            add("hierarchy.self_parent", Severity::error,
                "area " + way_ref(area.way_id) + " names itself as its parent ('" + area.parent_ref.text +
                    "'); it is treated as a root",
                {way_ref(area.way_id)}, area.line, location_of(area.polygon, area.level_text));
            continue;
        }
        area.parent = area.parent_ref.target;
    }
    {
        // Walk each parent chain once (0 = unvisited, 1 = on the current chain, 2 = done).
        std::vector<std::uint8_t> state(area_count, 0);
        std::vector<AreaIndex> chain;
        for (AreaIndex start = 0; start < area_count; ++start) {
            if (state[start]) continue;
            chain.clear();
            AreaIndex current = start;
            while (current != no_index && state[current] == 0) {
                state[current] = 1;
                chain.push_back(current);
                current = graph.areas_[current].parent;
            }
            if (current != no_index && state[current] == 1) {
                // A cycle: the chain from `current` to its end. Cut the link of the area that
                // comes first in the file so the result does not depend on where we started.
                const auto begin = std::find(chain.begin(), chain.end(), current);
                std::vector<AreaIndex> cycle(begin, chain.end());
                const auto first = std::min_element(cycle.begin(), cycle.end());
                std::rotate(cycle.begin(), first, cycle.end());
                std::vector<std::string> elements;
                std::string path;
                for (const AreaIndex member : cycle) {
                    elements.push_back(way_ref(graph.areas_[member].way_id));
                    path += elements.back() + " -> ";
                }
                path += elements.front();
                Area& cut = graph.areas_[cycle.front()];
                add("hierarchy.parent_cycle", Severity::error,
                    "osmAG:parent links form a cycle (" + path + "); the parent of " + way_ref(cut.way_id) +
                        " is ignored",
                    std::move(elements), cut.line, location_of(cut.polygon, cut.level_text));
                cut.parent = no_index;
            }
            for (const AreaIndex member : chain) state[member] = 2;
        }
    }
    for (const auto& area : graph.areas_) {
        if (area.parent == no_index) {
            graph.roots_.push_back(area.index);
        } else {
            graph.areas_[area.parent].children.push_back(area.index);
        }
    }
    for (const auto& area : graph.areas_) {
        if (area.children.empty()) graph.leaves_.push_back(area.index);
    }
    {
        std::vector<std::pair<AreaIndex, std::size_t>> stack;
        for (const AreaIndex root_area : graph.roots_) stack.emplace_back(root_area, 1);
        while (!stack.empty()) {
            const auto [index, depth] = stack.back();
            stack.pop_back();
            graph.depth_ = std::max(graph.depth_, depth);
            for (const AreaIndex child : graph.areas_[index].children) stack.emplace_back(child, depth + 1);
        }
    }

    // --- Levels and elevation ----------------------------------------------------------------
    std::map<int, std::map<double, std::size_t>> heights_by_floor;
    for (const auto& area : graph.areas_) {
        for (const double level : area.levels.values()) {
            graph.by_level_[level].push_back(area.index);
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
        graph.floor_heights_[floor] = best;
    }
    return graph;
}

}  // namespace osmag::model
