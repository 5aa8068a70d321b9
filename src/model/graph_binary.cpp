// AreaGraph::save / load: the graph in the prepared planner file (planning/prepared.hpp),
// in two parts (the passages and node tables apart, for a loader's second thread). Field
// by field in declaration order; every index read is checked against its bound.
#include <cmath>

#include "osmag/core/binary.hpp"
#include "osmag/model/area_graph.hpp"

namespace osmag::model {

namespace {

void put_levels(BinaryWriter& out, const LevelSet& levels, const std::string& text,
                const std::optional<double>& height) {
    out.put_vector(levels.values());
    out.put_string(text);
    out.put_bool(height.has_value());
    out.put(height.value_or(0.0));
}

void get_levels(BinaryReader& in, LevelSet& levels, std::string& text, std::optional<double>& height) {
    auto values = in.get_vector<double>("levels");
    for (std::size_t k = 0; k < values.size(); ++k)
        if (!std::isfinite(values[k]) || (k > 0 && !(values[k - 1] < values[k]))) in.fail("levels not ascending");
    for (const double v : values)
        if (!(std::abs(v) <= 1e6)) in.fail("level out of range");
    levels = LevelSet(std::move(values));
    text = in.get_string("level text");
    const bool has_height = in.get_bool("height");
    const double value = in.get<double>("height");
    if (has_height && !(value > 0.0 && value < 1e6)) in.fail("height out of range");
    if (has_height) height = value;
}

void put_reference(BinaryWriter& out, const Reference& r) {
    out.put_string(r.text);
    out.put<std::uint8_t>(static_cast<std::uint8_t>(r.method));
    out.put(r.target);
    out.put_vector(r.candidates);
}

Reference get_reference(BinaryReader& in, std::uint32_t areas) {
    Reference r;
    r.text = in.get_string("reference");
    r.method = in.get_enum(RefMethod::way_ref, "reference method");
    r.target = in.get_index(areas, "reference target", true);
    r.candidates = in.get_vector<AreaIndex>("reference candidates");
    in.check_indices(r.candidates, areas, "reference candidate");
    return r;
}

void put_area(BinaryWriter& out, const Area& a) {
    out.put_size(a.way);
    out.put(a.way_id);
    out.put_string(a.osmag_id);
    out.put_string(a.name);
    out.put<std::uint8_t>(static_cast<std::uint8_t>(a.type));
    out.put_string(a.type_text);
    put_levels(out, a.levels, a.level_text, a.height);
    put_reference(out, a.parent_ref);
    out.put(a.parent);
    out.put_vector(a.children);
    out.put_vector(a.node_ids);
    out.put_vector(a.polygon);
    out.put_bool(a.closed);
    out.put_vector(a.passages);
    out.put<std::int32_t>(a.line);
}

Area get_area(BinaryReader& in, AreaIndex index, std::uint32_t areas, std::uint32_t passages, std::size_t ways) {
    Area a;
    a.index = index;
    a.way = in.get<std::uint64_t>("area way");
    if (a.way >= ways) in.fail("area way out of range");
    a.way_id = in.get<io::ElementId>("area way id");
    a.osmag_id = in.get_string("osmAG:id");
    a.name = in.get_string("name");
    a.type = in.get_enum(AreaType::unknown, "area type");
    a.type_text = in.get_string("area type text");
    get_levels(in, a.levels, a.level_text, a.height);
    a.parent_ref = get_reference(in, areas);
    a.parent = in.get_index(areas, "parent", true);
    a.children = in.get_vector<AreaIndex>("children");
    in.check_indices(a.children, areas, "child");
    a.node_ids = in.get_vector<io::ElementId>("area nodes");
    a.polygon = in.get_vector<LocalPoint>("polygon");
    in.check_points(a.polygon, "polygon");
    a.closed = in.get_bool("closed");
    a.passages = in.get_vector<PassageIndex>("area passages");
    in.check_indices(a.passages, passages, "area passage");
    a.line = in.get<std::int32_t>("line");
    return a;
}

void put_passage(BinaryWriter& out, const Passage& p) {
    out.put_size(p.way);
    out.put(p.way_id);
    out.put_string(p.osmag_id);
    out.put_string(p.name);
    out.put_vector(p.node_ids);
    out.put_vector(p.points);
    put_reference(out, p.from);
    put_reference(out, p.to);
    put_levels(out, p.levels, p.level_text, p.height);
    out.put<std::int32_t>(p.line);
}

Passage get_passage(BinaryReader& in, PassageIndex index, std::uint32_t areas, std::size_t ways) {
    Passage p;
    p.index = index;
    p.way = in.get<std::uint64_t>("passage way");
    if (p.way >= ways) in.fail("passage way out of range");
    p.way_id = in.get<io::ElementId>("passage way id");
    p.osmag_id = in.get_string("osmAG:id");
    p.name = in.get_string("name");
    p.node_ids = in.get_vector<io::ElementId>("passage nodes");
    p.points = in.get_vector<LocalPoint>("passage points");
    in.check_points(p.points, "passage points");
    p.from = get_reference(in, areas);
    p.to = get_reference(in, areas);
    get_levels(in, p.levels, p.level_text, p.height);
    p.line = in.get<std::int32_t>("line");
    return p;
}

/// The hierarchy is a forest as the builder leaves it: parents acyclic, children the
/// areas naming them, roots the parentless, leaves the childless (queries walk up it).
void check_hierarchy(BinaryReader& in, const std::vector<Area>& areas, const std::vector<AreaIndex>& roots,
                     const std::vector<AreaIndex>& leaves) {
    const std::size_t n = areas.size();
    std::vector<char> state(n, 0);  // 0 unseen, 1 on the current walk, 2 known to end at a root
    std::vector<AreaIndex> walk;
    for (AreaIndex start = 0; start < n; ++start) {
        walk.clear();
        for (AreaIndex x = start; x != no_index && state[x] != 2; x = areas[x].parent) {
            if (state[x] == 1) in.fail("the hierarchy has a cycle");
            state[x] = 1;
            walk.push_back(x);
        }
        for (const AreaIndex x : walk) state[x] = 2;
    }
    std::size_t children = 0, parentless = 0, childless = 0;
    for (const auto& a : areas) {
        for (const AreaIndex c : a.children)
            if (areas[c].parent != a.index) in.fail("a child that names another parent");
        children += a.children.size();
        parentless += a.parent == no_index;
        childless += a.children.empty();
    }
    if (children != n - parentless || roots.size() != parentless || leaves.size() != childless)
        in.fail("the hierarchy's children, roots or leaves do not match the parents");
    for (const AreaIndex r : roots)
        if (areas[r].parent != no_index) in.fail("a root with a parent");
    for (const AreaIndex l : leaves)
        if (!areas[l].children.empty()) in.fail("a leaf with children");
}

}  // namespace

void AreaGraph::save(BinaryWriter& out) const {
    const GeoPoint origin = frame_.origin();
    out.put(origin.lat), out.put(origin.lon);
    out.put_bool(root_node_.has_value());
    out.put(root_node_.value_or(0));
    out.put_count(areas_.size());
    out.put_count(passages_.size());
    for (const auto& a : areas_) put_area(out, a);
    out.put_vector(roots_);
    out.put_vector(leaves_);
    out.put_size(depth_);
    out.put_count(by_level_.size());
    for (const auto& [level, members] : by_level_) out.put(level), out.put_vector(members);
    for (const std::size_t n : {reference_stats_.osmag_id, reference_stats_.way_id, reference_stats_.name,
                                reference_stats_.dangling, reference_stats_.ambiguous})
        out.put_size(n);
    out.put_count(floor_heights_.size());
    for (const auto& [floor, height] : floor_heights_) out.put<std::int32_t>(floor), out.put(height);
    out.put(default_floor_height_);
    out.put_vector(all_levels_);
}

void AreaGraph::save_passage_tables(BinaryWriter& out) const {
    out.put_count(areas_.size());
    out.put_count(passages_.size());
    for (const auto& p : passages_) put_passage(out, p);
    save_nodes(out);
}

void AreaGraph::save_nodes(BinaryWriter& out) const {
    if (!node_ids_.empty() || document_->nodes.empty()) {
        out.put_vector(node_ids_);
    } else {
        std::vector<io::ElementId> ids;
        ids.reserve(document_->nodes.size());
        for (const auto& node : document_->nodes) ids.push_back(node.id);
        out.put_vector(ids);
    }
    out.put_vector(node_points_);
    out.put_bools(node_valid_);
}

AreaGraph::PassageTables AreaGraph::read_passage_tables(BinaryReader& in, std::size_t ways) {
    PassageTables t;
    const std::size_t area_count = in.get_count("areas"), passage_count = in.get_count("passages");
    if (area_count >= no_index || passage_count >= no_index) in.fail("too many elements");
    t.areas = static_cast<std::uint32_t>(area_count);
    const auto passages = static_cast<std::uint32_t>(passage_count);
    reserve_huge(t.passages, passages);
    for (PassageIndex p = 0; p < passages; ++p) t.passages.push_back(get_passage(in, p, t.areas, ways));
    t.node_ids = in.get_vector<io::ElementId>("node ids");
    t.node_points = in.get_vector<LocalPoint>("node points");
    t.node_valid = in.get_bools("node flags");
    if (t.node_points.size() != t.node_ids.size() || t.node_valid.size() != t.node_ids.size())
        in.fail("node tables of different sizes");
    for (std::size_t i = 0; i < t.node_points.size(); ++i)
        if (t.node_valid[i]) in.check_point(t.node_points[i].x, t.node_points[i].y, "node point");
    in.expect_end();
    return t;
}

AreaGraph AreaGraph::load(BinaryReader& in, const io::Document& document, std::size_t ways,
                          const std::function<PassageTables()>& passage_tables) {
    AreaGraph g;
    g.document_ = &document;
    const double lat = in.get<double>("origin"), lon = in.get<double>("origin");
    if (!(std::abs(lat) <= 90.0) || !(std::abs(lon) <= 180.0)) in.fail("origin out of range");
    g.frame_ = LocalFrame(lat, lon);
    const bool has_root = in.get_bool("root");
    const auto root = in.get<io::ElementId>("root");
    if (has_root) g.root_node_ = root;
    const std::size_t area_count = in.get_count("areas"), passage_count = in.get_count("passages");
    if (area_count >= no_index || passage_count >= no_index) in.fail("too many elements");
    const auto areas = static_cast<std::uint32_t>(area_count), passages = static_cast<std::uint32_t>(passage_count);
    reserve_huge(g.areas_, areas);
    for (AreaIndex a = 0; a < areas; ++a) g.areas_.push_back(get_area(in, a, areas, passages, ways));
    g.roots_ = in.get_vector<AreaIndex>("roots");
    g.leaves_ = in.get_vector<AreaIndex>("leaves");
    in.check_indices(g.roots_, areas, "root");
    in.check_indices(g.leaves_, areas, "leaf");
    check_hierarchy(in, g.areas_, g.roots_, g.leaves_);
    g.depth_ = in.get<std::uint64_t>("depth");
    const std::size_t levels = in.get_count("levels", 12);
    for (std::size_t k = 0; k < levels; ++k) {
        const double level = in.get<double>("level");
        if (!(std::abs(level) <= 1e6)) in.fail("level out of range");
        auto& members = g.by_level_[level];
        members = in.get_vector<AreaIndex>("level members");
        in.check_indices(members, areas, "level member");
    }
    for (std::size_t* n : {&g.reference_stats_.osmag_id, &g.reference_stats_.way_id, &g.reference_stats_.name,
                           &g.reference_stats_.dangling, &g.reference_stats_.ambiguous})
        *n = in.get<std::uint64_t>("reference counts");
    const std::size_t floors = in.get_count("floor heights", 12);
    for (std::size_t k = 0; k < floors; ++k) {
        const auto floor = in.get<std::int32_t>("floor");
        g.floor_heights_[floor] = in.get<double>("floor height");
    }
    g.default_floor_height_ = in.get<double>("default floor height");
    if (!(g.default_floor_height_ > 0.0 && g.default_floor_height_ < 1e6)) in.fail("floor height out of range");
    for (const auto& [floor, height] : g.floor_heights_)
        if (!(height > 0.0 && height < 1e6)) in.fail("floor height out of range");
    g.all_levels_ = in.get_vector<double>("all levels");
    for (const double level : g.all_levels_)
        if (!(std::abs(level) <= 1e6)) in.fail("level out of range");
    in.expect_end();
    PassageTables tables = passage_tables();
    if (tables.areas != areas || tables.passages.size() != passages)
        in.fail("the passage tables were saved with another graph");
    g.passages_ = std::move(tables.passages);
    g.node_ids_ = std::move(tables.node_ids);
    g.node_points_ = std::move(tables.node_points);
    g.node_valid_ = std::move(tables.node_valid);
    // Planning needs no index: they are built when something first looks an element up.
    g.index_once_ = std::make_unique<std::once_flag>();
    return g;
}

void AreaGraph::ensure_indexes() const {
    if (index_once_) std::call_once(*index_once_, [this] { index_elements(); });
}

// The id and name indexes, in element order (the first of a duplicate way id wins, as
// when building).
void AreaGraph::index_elements() const {
    area_by_way_.reserve(areas_.size());
    passage_by_way_.reserve(passages_.size());
    node_by_id_.reserve(node_ids_.size());
    for (std::size_t i = 0; i < node_ids_.size(); ++i) node_by_id_.emplace(node_ids_[i], i);
    for (const auto& a : areas_) {
        area_by_way_.emplace(a.way_id, a.index);
        if (!a.osmag_id.empty()) area_by_osmag_id_.emplace(a.osmag_id, a.index);
        if (!a.name.empty()) area_by_name_.emplace(a.name, a.index);
    }
    for (const auto& p : passages_) {
        passage_by_way_.emplace(p.way_id, p.index);
        if (!p.osmag_id.empty()) passage_by_osmag_id_.emplace(p.osmag_id, p.index);
        if (!p.name.empty()) passage_by_name_.emplace(p.name, p.index);
    }
}

}  // namespace osmag::model
