// The validator's entry points, check selection and the catalogue of codes.
#include "osmag/validation/validator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "checks.hpp"
#include "osmag/core/parallel.hpp"

namespace osmag::validation {

std::vector<std::string> split_patterns(const std::string& text) {
    std::vector<std::string> patterns;
    std::string current;
    for (const char c : text + ",") {
        if (c == ',') {
            const auto begin = current.find_first_not_of(" \t");
            if (begin != std::string::npos) {
                const auto end = current.find_last_not_of(" \t");
                patterns.push_back(current.substr(begin, end - begin + 1));
            }
            current.clear();
        } else {
            current += c;
        }
    }
    return patterns;
}

bool glob_match(const std::string& pattern, const std::string& text) {
    // Iterative matching with one backtrack point per '*': linear-ish, no recursion.
    std::size_t p = 0, t = 0, star = std::string::npos, resume = 0;
    while (t < text.size()) {
        if (p < pattern.size() && pattern[p] == '*') {
            star = p++;
            resume = t;
        } else if (p < pattern.size() && pattern[p] == text[t]) {
            ++p, ++t;
        } else if (star != std::string::npos) {
            p = star + 1;
            t = ++resume;
        } else {
            return false;
        }
    }
    while (p < pattern.size() && pattern[p] == '*') ++p;
    return p == pattern.size();
}

CheckFilter::CheckFilter(std::vector<std::string> patterns) : patterns_(std::move(patterns)) {
    default_enabled_ = patterns_.empty() || patterns_.front().rfind('-', 0) == 0;
}

bool CheckFilter::enabled(const std::string& code) const {
    bool on = default_enabled_;
    for (const auto& pattern : patterns_) {
        const bool negative = !pattern.empty() && pattern[0] == '-';
        const std::string glob = negative || (!pattern.empty() && pattern[0] == '+') ? pattern.substr(1) : pattern;
        if (glob_match(glob, code)) on = !negative;
    }
    return on;
}

const std::vector<CheckInfo>& check_catalog() {
    static const std::vector<CheckInfo> catalog{
        {"osm.missing_node", Severity::error, "a way refers to a node that is not in the file", true},
        {"osm.duplicate_id", Severity::error, "two elements of one type share an id", true},
        {"osm.way_too_short", Severity::error, "a way has too few nodes", true},
        {"osm.bad_coordinate", Severity::error, "a node's lat/lon is missing, not numeric or out of range", true},
        {"reference.dangling", Severity::error, "osmAG:parent/from/to names no area (includes a missing parent)", true},
        {"reference.ambiguous", Severity::error, "osmAG:parent/from/to matches several areas", true},
        {"hierarchy.parent_cycle", Severity::error, "osmAG:parent links form a cycle", true},
        {"hierarchy.self_parent", Severity::error, "an area names itself as parent", true},
        {"level.unparseable", Severity::error, "a level value is not a level", true},
        {"area.not_closed", Severity::error, "an area's way does not end where it starts", false},
        {"area.too_few_vertices", Severity::error, "an area has fewer than 3 distinct vertices", false},
        {"area.repeated_vertex", Severity::warning, "an area repeats a vertex consecutively", false},
        {"area.self_intersection", Severity::error, "an area's boundary meets itself", false},
        {"area.zero_area", Severity::error, "all vertices of an area lie on one line", false},
        {"area.spike", Severity::error, "an area's boundary turns back on itself (zero-width spike)", false},
        {"area.missing_type", Severity::warning, "an area has no osmAG:areaType", false},
        {"area.unknown_type", Severity::warning, "an area's osmAG:areaType is not a known type", false},
        {"area.missing_level", Severity::error, "an area with a parent has no level", false},
        {"area.near_duplicate_node", Severity::warning, "two areas on a common level have distinct nodes closer than the duplicate tolerance", false},
        {"hierarchy.child_outside_parent", Severity::error, "a child area is not inside its parent", false},
        {"hierarchy.level_mismatch", Severity::error, "a child's level is not among its parent's levels", false},
        {"hierarchy.leaf_type_parent", Severity::warning, "a room/corridor/stairs/elevator area has children", false},
        {"overlap.siblings", Severity::error, "two children of one parent on one level overlap", false},
        {"overlap.unrelated", Severity::warning, "two areas on one level overlap and neither contains the other in the hierarchy", false},
        {"overlap.contained", Severity::info, "an area lies inside another on its level that is not its ancestor", false},
        {"passage.too_few_nodes", Severity::error, "a passage has fewer than 2 distinct nodes", false},
        {"passage.many_nodes", Severity::warning, "a passage has more than 2 nodes", false},
        {"passage.missing_end", Severity::error, "a passage lacks osmAG:from or osmAG:to", false},
        {"passage.same_area", Severity::error, "a passage joins an area to itself", false},
        {"passage.node_off_boundary", Severity::error, "a passage node is not on the boundary of its area", false},
        {"passage.not_on_shared_boundary", Severity::error, "a passage is not along the boundary its two areas share", false},
        {"passage.duplicate", Severity::warning, "several passages join the same areas with the same nodes", false},
        {"passage.child_parent", Severity::error, "a passage joins an area to its own ancestor", false},
        {"vertical.unlinked", Severity::warning, "stairs/elevator areas are not linked to another level", false},
        {"vertical.passage_level", Severity::warning, "an inter-floor passage's level is not the upper floor's", false},
        {"level.passage_mismatch", Severity::error, "a passage's level differs from both of its areas' levels", false},
        {"graph.disconnected", Severity::warning, "the leaf area graph falls apart into components", false},
        {"graph.isolated_area", Severity::warning, "a leaf area has no passage", false},
    };
    return catalog;
}

namespace detail {

namespace {

AreaShape shape_of(const model::Area& area) {
    AreaShape shape;
    shape.ring = geometry::without_consecutive_repeats(area.polygon);
    shape.box = geometry::bounding_box(shape.ring);
    shape.usable = shape.ring.size() >= 3 && !geometry::all_collinear(shape.ring);
    if (!shape.usable) return shape;
    shape.spikes = geometry::collinear_spikes(shape.ring);
    shape.crossings = geometry::self_intersections(shape.ring);
    // A spike a-b-a repeats a: the edges meeting there touch. The spike explains them,
    // so they are not listed again as self-intersections.
    const std::size_t n = shape.ring.size();
    std::vector<geometry::LocalPoint> spike_points;
    for (const std::size_t s : shape.spikes)
        for (const std::size_t v : {(s + n - 1) % n, s, (s + 1) % n}) spike_points.push_back(shape.ring[v]);
    shape.crossings.erase(
        std::remove_if(shape.crossings.begin(), shape.crossings.end(),
                       [&](const geometry::SelfIntersection& hit) {
                           return !hit.proper &&
                                  std::find(spike_points.begin(), spike_points.end(), hit.point) != spike_points.end();
                       }),
        shape.crossings.end());
    shape.simple = shape.spikes.empty() && shape.crossings.empty();
    return shape;
}

}  // namespace

std::vector<AreaShape> area_shapes(const model::AreaGraph& graph, unsigned threads) {
    std::vector<AreaShape> shapes(graph.areas().size());
    parallel_for(shapes.size(), threads, [&](std::size_t a) { shapes[a] = shape_of(graph.area(a)); });
    return shapes;
}

Context::Context(const model::AreaGraph& g, const ValidationOptions& o, const std::vector<AreaShape>& s,
                 Diagnostics& out)
    : graph(g), options(o), shapes(s), filter_(o.checks), out_(out) {}

Diagnostic Context::make(std::string code, Severity severity, std::string message, std::vector<std::string> elements,
                         int line) const {
    return Diagnostic::make(severity, std::move(code), std::move(message))
        .about(std::move(elements))
        .in(graph.document().source_name, line);
}

std::string way_ref(io::ElementId id) { return io::ElementRef{io::ElementType::way, id}.str(); }
std::string node_ref(io::ElementId id) { return io::ElementRef{io::ElementType::node, id}.str(); }

std::string Context::area_ref(model::AreaIndex index) const { return way_ref(graph.area(index).way_id); }
std::string Context::passage_ref(model::PassageIndex index) const { return way_ref(graph.passage(index).way_id); }

std::string Context::describe_area(model::AreaIndex index) const {
    const auto& area = graph.area(index);
    if (area.name.empty()) return "area " + area_ref(index);
    return "area \"" + area.name + "\" (" + area_ref(index) + ")";
}

std::string Context::describe_passage(model::PassageIndex index) const {
    const auto& passage = graph.passage(index);
    if (passage.name.empty()) return "passage " + passage_ref(index);
    return "passage \"" + passage.name + "\" (" + passage_ref(index) + ")";
}

bool Context::is_ancestor(model::AreaIndex ancestor, model::AreaIndex area) const {
    std::size_t steps = 0;
    for (auto current = graph.area(area).parent; current != model::no_index && steps <= graph.areas().size();
         current = graph.area(current).parent, ++steps) {
        if (current == ancestor) return true;
    }
    return false;
}

Location Context::location_of_area(model::AreaIndex index) const {
    const auto& area = graph.area(index);
    Location location;
    location.level = area.level_text;
    if (!area.polygon.empty()) location.x = area.polygon.front().x, location.y = area.polygon.front().y;
    return location;
}

namespace {
std::string fixed(double value, int digits) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
    return buffer;
}
}  // namespace

std::string metres(double value) {
    if (value != 0.0 && std::abs(value) < 0.01) return fixed(value * 1000.0, 2) + " mm";
    return fixed(value, 2) + " m";
}

std::string square_metres(double value) {
    if (value != 0.0 && std::abs(value) < 0.01) return fixed(value, 6) + " m²";
    return fixed(value, 2) + " m²";
}

Shape point_shape(geometry::LocalPoint p) { return Shape{Shape::Kind::point, {{{p.x, p.y}}}}; }

Shape line_shape(const std::vector<geometry::LocalPoint>& points) {
    Shape shape{Shape::Kind::line, {{}}};
    for (const auto& p : points) shape.rings[0].push_back({p.x, p.y});
    return shape;
}

Shape polygon_shape(const std::vector<geometry::Ring>& rings) {
    Shape shape{Shape::Kind::polygon, {}};
    for (const auto& ring : rings) {
        std::vector<std::array<double, 2>> closed;
        for (const auto& p : ring) closed.push_back({p.x, p.y});
        if (!closed.empty()) closed.push_back(closed.front());
        shape.rings.push_back(std::move(closed));
    }
    return shape;
}

}  // namespace detail

namespace {

Diagnostics run(const model::AreaGraph& graph, const Diagnostics* load, const ValidationOptions& options) {
    Diagnostics out;
    const auto shapes = detail::area_shapes(graph, options.threads);
    detail::Context context(graph, options, shapes, out);
    if (load) {
        for (const auto& d : *load) {
            if (context.on(d.code)) out.add(d);
        }
    } else {
        detail::check_load_problems(context);
    }
    // The groups read the graph and the shapes only: they run at once, each into its own
    // list, joined in this order, so the result is that of one thread.
    using Group = void (*)(detail::Context&);
    const Group groups[] = {detail::check_areas,  detail::check_hierarchy, detail::check_overlaps,
                            detail::check_passages, detail::check_levels, detail::check_graph,
                            detail::check_near_duplicate_nodes};
    constexpr std::size_t group_count = sizeof groups / sizeof groups[0];
    // The slowest groups (hierarchy, overlaps, near-duplicate nodes) start first.
    constexpr std::size_t start_order[group_count] = {1, 2, 6, 0, 3, 4, 5};
    std::vector<Diagnostics> found(group_count);
    parallel_for(group_count, options.threads, [&](std::size_t k) {
        const std::size_t g = start_order[k];
        detail::Context group(graph, options, shapes, found[g]);
        groups[g](group);
    });
    for (auto& part : found)
        for (auto& d : part.items()) out.add(std::move(d));
    auto& items = out.items();
    std::stable_sort(items.begin(), items.end(), [](const Diagnostic& a, const Diagnostic& b) {
        // Unknown lines (0) last; then by line and code.
        const int la = a.line > 0 ? a.line : INT32_MAX, lb = b.line > 0 ? b.line : INT32_MAX;
        return la != lb ? la < lb : a.code < b.code;
    });
    return out;
}

}  // namespace

Diagnostics validate(const model::AreaGraph& graph, const ValidationOptions& options) {
    return run(graph, nullptr, options);
}

Diagnostics validate(const model::AreaGraph& graph, const Diagnostics& load, const ValidationOptions& options) {
    return run(graph, &load, options);
}

}  // namespace osmag::validation
