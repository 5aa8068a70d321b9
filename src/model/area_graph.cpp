#include "osmag/model/area_graph.hpp"

#include "graph_builder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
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
        case RefMethod::way_ref: return "way_ref";
    }
    return "none";
}

namespace {

std::optional<io::ElementId> parse_element_id(std::string_view text) noexcept {
    if (text.empty()) return std::nullopt;
    io::ElementId id = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), id);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return id;
}

/// The values of a multimap key, ascending.
template <typename Index>
std::vector<Index> lookup(const std::unordered_multimap<std::string, Index>& map, std::string_view key) {
    std::vector<Index> found;
    const auto [first, last] = map.equal_range(std::string(key));
    for (auto it = first; it != last; ++it) found.push_back(it->second);
    std::sort(found.begin(), found.end());
    return found;
}

/// The order in which a reference's text is tried, shared by the map's own references
/// (AreaGraph::resolve) and a user's (AreaGraph::resolve_element): the first step whose
/// `find(step, text)` is not empty wins; dangling when none is.
template <typename Found, typename Find>
std::pair<RefMethod, Found> first_match(std::string_view text, Find&& find) {
    for (const RefMethod step : {RefMethod::osmag_id, RefMethod::way_id, RefMethod::name}) {
        Found found = find(step, text);
        if (!found.empty()) return {step, std::move(found)};
    }
    return {RefMethod::dangling, Found{}};
}

/// The areas one step of the order matched; a single one (the common case, a way id)
/// is kept without allocating.
struct AreaMatches {
    AreaIndex only = no_index;       ///< the match when there is exactly one
    std::vector<AreaIndex> several;  ///< the matches when there are more
    void assign(std::vector<AreaIndex> matches) {
        if (matches.size() == 1) only = matches.front();
        else several = std::move(matches);
    }
    bool empty() const noexcept { return only == no_index && several.empty(); }
};

/// The element matches of one step of the order.
struct Matches {
    std::vector<AreaIndex> areas;
    std::vector<PassageIndex> passages;
    bool empty() const noexcept { return areas.empty() && passages.empty(); }
};

constexpr std::string_view way_prefix = "way/";

}  // namespace

Reference AreaGraph::resolve(std::string_view text, const LevelSet& referrer_levels) const {
    Reference reference;
    reference.text = std::string(text);
    if (text.empty()) return reference;
    auto [method, found] = first_match<AreaMatches>(text, [this](RefMethod step, std::string_view key) {
        AreaMatches matches;
        if (step == RefMethod::way_id) {
            if (const auto way_id = parse_element_id(key)) {
                if (const auto area = find_area_by_way(*way_id)) matches.only = *area;
            }
        } else {
            matches.assign(step == RefMethod::osmag_id ? find_areas_by_osmag_id(key) : find_areas_by_name(key));
        }
        return matches;
    });
    reference.method = method;
    if (found.only != no_index) {
        reference.target = found.only;
        return reference;
    }
    if (method == RefMethod::name) {
        // Several areas of that name: the one sharing a level with the referrer, if unique.
        std::vector<AreaIndex> same_level;
        for (const AreaIndex candidate : found.several) {
            if (areas_[candidate].levels.intersects(referrer_levels)) same_level.push_back(candidate);
        }
        if (same_level.size() == 1) {
            reference.target = same_level.front();
            return reference;
        }
    }
    if (method != RefMethod::dangling) {
        reference.method = RefMethod::ambiguous;
        reference.candidates = std::move(found.several);
    }
    return reference;
}

ElementMatches AreaGraph::resolve_element(std::string_view text) const {
    ElementMatches result;
    result.text = std::string(text);
    if (text.empty()) return result;
    const auto by_way = [this](io::ElementId way_id) {
        Matches found;
        if (const auto area = find_area_by_way(way_id)) found.areas.push_back(*area);
        if (const auto passage = find_passage_by_way(way_id)) found.passages.push_back(*passage);
        return found;
    };
    std::pair<RefMethod, Matches> match;
    const auto explicit_way = text.substr(0, way_prefix.size()) == way_prefix
                                  ? parse_element_id(text.substr(way_prefix.size()))
                                  : std::nullopt;
    if (explicit_way) {
        match = {RefMethod::way_ref, by_way(*explicit_way)};
        if (match.second.empty()) match.first = RefMethod::dangling;
    } else {
        match = first_match<Matches>(text, [&](RefMethod step, std::string_view key) {
            if (step == RefMethod::osmag_id)
                return Matches{find_areas_by_osmag_id(key), find_passages_by_osmag_id(key)};
            if (step == RefMethod::name) return Matches{find_areas_by_name(key), find_passages_by_name(key)};
            const auto way_id = parse_element_id(key);
            return way_id ? by_way(*way_id) : Matches{};
        });
    }
    result.method = match.first;
    result.areas = std::move(match.second.areas);
    result.passages = std::move(match.second.passages);
    return result;
}

std::string describe(const AreaGraph& graph, const ElementMatches& matches) {
    const std::string quoted = "'" + matches.text + "'";
    if (!matches.found()) {
        if (matches.method == RefMethod::dangling && matches.text.rfind(way_prefix, 0) == 0 &&
            parse_element_id(std::string_view(matches.text).substr(way_prefix.size())))
            return "no area or passage is " + matches.text;
        return "no area or passage has the osmAG:id, way id or name " + quoted;
    }
    const auto count = [](std::size_t n, const char* one, const char* several) {
        return std::to_string(n) + ' ' + (n == 1 ? one : several);
    };
    std::string text;
    if (!matches.areas.empty()) text = count(matches.areas.size(), "area", "areas");
    if (!matches.areas.empty() && !matches.passages.empty()) text += " and ";
    if (!matches.passages.empty()) text += count(matches.passages.size(), "passage", "passages");
    switch (matches.method) {
        case RefMethod::osmag_id: text += " with osmAG:id " + quoted; break;
        case RefMethod::name: text += " named " + quoted; break;
        case RefMethod::way_ref: text += " with way id " + matches.text.substr(way_prefix.size()); break;
        default: text += " with way id " + matches.text; break;
    }
    std::string refs;
    for (const AreaIndex area : matches.areas) refs += (refs.empty() ? "" : ", ") + graph.area(area).ref().str();
    for (const PassageIndex passage : matches.passages)
        refs += (refs.empty() ? "" : ", ") + graph.passage(passage).ref().str();
    return text + " (" + refs + ")";
}

std::optional<LocalPoint> AreaGraph::node_point(io::ElementId id) const noexcept {
    ensure_indexes();
    const auto it = node_by_id_.find(id);
    if (it == node_by_id_.end() || !node_valid_[it->second]) return std::nullopt;
    return node_points_[it->second];
}

std::optional<AreaIndex> AreaGraph::find_area_by_way(io::ElementId way_id) const noexcept {
    ensure_indexes();
    const auto it = area_by_way_.find(way_id);
    if (it == area_by_way_.end()) return std::nullopt;
    return it->second;
}

std::optional<PassageIndex> AreaGraph::find_passage_by_way(io::ElementId way_id) const noexcept {
    ensure_indexes();
    const auto it = passage_by_way_.find(way_id);
    if (it == passage_by_way_.end()) return std::nullopt;
    return it->second;
}

std::vector<AreaIndex> AreaGraph::find_areas_by_osmag_id(std::string_view id) const {
    ensure_indexes();
    return lookup(area_by_osmag_id_, id);
}

std::vector<AreaIndex> AreaGraph::find_areas_by_name(std::string_view name) const {
    ensure_indexes();
    return lookup(area_by_name_, name);
}

std::vector<PassageIndex> AreaGraph::find_passages_by_osmag_id(std::string_view id) const {
    ensure_indexes();
    return lookup(passage_by_osmag_id_, id);
}

std::vector<PassageIndex> AreaGraph::find_passages_by_name(std::string_view name) const {
    ensure_indexes();
    return lookup(passage_by_name_, name);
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
    return GraphBuilder(document, diagnostics, options).build();
}

}  // namespace osmag::model
