// Internal: the state shared by the check families of the validator.
#pragma once

#include <string>
#include <vector>

#include "osmag/geometry/polygon.hpp"
#include "osmag/validation/validator.hpp"

namespace osmag::validation::detail {

/// An area's boundary prepared once: consecutive repeats removed.
struct AreaShape {
    geometry::Ring ring;
    geometry::Box box;
    bool usable = false;  ///< >= 3 distinct, not all collinear
    bool simple = false;  ///< usable and no spike, no self-intersection
    std::vector<std::size_t> spikes;                        ///< indices into ring
    std::vector<geometry::SelfIntersection> crossings;      ///< edges index ring
};

/// Every area's ring and its shape problems, prepared once for all checks (on `threads`
/// threads, 0: every core; the same on any number).
std::vector<AreaShape> area_shapes(const model::AreaGraph& graph, unsigned threads);

/// What a group of checks reads (the graph, the options, the prepared shapes) and where it
/// writes: one Context per group, so groups run at once.
class Context {
public:
    Context(const model::AreaGraph& graph, const ValidationOptions& options, const std::vector<AreaShape>& shapes,
            Diagnostics& out);

    const model::AreaGraph& graph;
    const ValidationOptions& options;
    const std::vector<AreaShape>& shapes;

    bool on(const std::string& code) const { return filter_.enabled(code); }
    /// A diagnostic with file and the first element's line filled in.
    Diagnostic make(std::string code, Severity severity, std::string message, std::vector<std::string> elements,
                    int line) const;
    void add(Diagnostic diagnostic) { out_.add(std::move(diagnostic)); }

    /// "area "E1-F1-COR-01" (way/-178014)" or "area way/-178014" without a name.
    std::string describe_area(model::AreaIndex index) const;
    std::string describe_passage(model::PassageIndex index) const;
    std::string area_ref(model::AreaIndex index) const;
    std::string passage_ref(model::PassageIndex index) const;
    /// True when `ancestor` is a proper ancestor of `area` in the (cycle-free) hierarchy.
    bool is_ancestor(model::AreaIndex ancestor, model::AreaIndex area) const;
    Location location_of_area(model::AreaIndex index) const;

private:
    CheckFilter filter_;
    Diagnostics& out_;
};

/// "12.35 m" style numbers for messages.
std::string metres(double value);
std::string square_metres(double value);
std::string node_ref(io::ElementId id);
std::string way_ref(io::ElementId id);
Shape point_shape(geometry::LocalPoint p);
Shape line_shape(const std::vector<geometry::LocalPoint>& points);
Shape polygon_shape(const std::vector<geometry::Ring>& rings);

void check_load_problems(Context& context);  // re-derives reader/model diagnostics
void check_areas(Context& context);
void check_hierarchy(Context& context);
void check_overlaps(Context& context);
void check_passages(Context& context);
void check_levels(Context& context);
void check_graph(Context& context);
void check_near_duplicate_nodes(Context& context);

}  // namespace osmag::validation::detail
