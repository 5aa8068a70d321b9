// The prepared planner file: header, INFO (versions, checksums, profile, options), the
// map's ways, the graph, then the planner's parts (prepared_parts.cpp). Written a section
// at a time and atomically; read from one memory mapping.
#include "osmag/planning/prepared.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "osmag/core/binary.hpp"
#include "osmag/io/atomic_file.hpp"
#include "osmag/version.hpp"
#include "planner_core.hpp"
#include "prepared_format.hpp"

namespace osmag::planning {

namespace {

using Kind = PreparedError::Kind;

void put_rules(BinaryWriter& out, const std::vector<TagRule>& rules) {
    out.put_count(rules.size());
    for (const auto& r : rules) {
        out.put<std::uint8_t>(static_cast<std::uint8_t>(r.scope));
        out.put_string(r.match.key);
        out.put_string(r.match.value);
        out.put(r.value);
    }
}

std::vector<TagRule> get_rules(BinaryReader& in) {
    std::vector<TagRule> rules(in.get_count("profile rules", 17));
    for (auto& r : rules) {
        r.scope = in.get_enum(Scope::any, "rule scope");
        r.match.key = in.get_string("rule key");
        r.match.value = in.get_string("rule value");
        r.value = in.get<double>("rule value");
    }
    return rules;
}

// What parse_profile allows (speeds > 0, times, factors and the radius finite).
void check_profile(const BinaryReader& in, const Profile& p) {
    const auto speed = [](double v) { return v > 0.0 && v < 1e6; };
    const auto time = [](double v) { return v >= 0.0 && v < 1e12; };
    bool ok = speed(p.speed_mps) && (!p.stairs_speed_mps || speed(*p.stairs_speed_mps)) && time(p.elevator_wait_s) &&
              speed(p.elevator_speed_mps) && p.radius_m >= 0.0 && p.radius_m < 1e6 && p.max_step_m >= 0.0;
    for (const auto* rules : {&p.forbidden, &p.penalties_s})
        for (const auto& r : *rules) ok = ok && time(r.value);
    for (const auto& r : p.factors) ok = ok && r.value > 0.0 && r.value < 1e12;
    if (!ok) in.fail("profile values out of range");
}

void put_profile(BinaryWriter& out, const Profile& p) {
    out.put_string(p.name);
    out.put(p.speed_mps);
    out.put_bool(p.stairs_speed_mps.has_value());
    out.put(p.stairs_speed_mps.value_or(0.0));
    out.put(p.elevator_wait_s);
    out.put(p.elevator_speed_mps);
    out.put(p.radius_m);
    out.put(p.max_step_m);
    out.put_strings(p.forbidden_area_types);
    put_rules(out, p.forbidden);
    put_rules(out, p.factors);
    put_rules(out, p.penalties_s);
}

Profile get_profile(BinaryReader& in) {
    Profile p;
    p.name = in.get_string("profile name");
    p.speed_mps = in.get<double>("speed");
    const bool stairs = in.get_bool("stairs");
    const double stairs_speed = in.get<double>("stairs speed");
    p.stairs_speed_mps = stairs ? std::optional<double>(stairs_speed) : std::nullopt;
    p.elevator_wait_s = in.get<double>("elevator wait");
    p.elevator_speed_mps = in.get<double>("elevator speed");
    p.radius_m = in.get<double>("radius");
    p.max_step_m = in.get<double>("max step");
    p.forbidden_area_types = in.get_strings("forbidden area types");
    p.forbidden = get_rules(in);
    p.factors = get_rules(in);
    p.penalties_s = get_rules(in);
    check_profile(in, p);
    return p;
}

// The precomputation's fields first (the options checksum covers them), then the query's.
void put_precompute(BinaryWriter& out, const PlannerOptions& o, const model::BuildOptions& build) {
    out.put_bool(o.hierarchy);
    out.put_size(o.store_paths_max_passages);
    out.put_size(o.landmarks);
    out.put_bool(o.skip_dead_ends);
    out.put_bool(build.origin.has_value());
    out.put(build.origin.value_or(model::GeoPoint{}).lat);
    out.put(build.origin.value_or(model::GeoPoint{}).lon);
    out.put(build.default_floor_height);
}

void get_precompute(BinaryReader& in, PlannerOptions& o, model::BuildOptions& build) {
    o.hierarchy = in.get_bool("hierarchy");
    o.store_paths_max_passages = in.get<std::uint64_t>("stored paths");
    o.landmarks = in.get<std::uint64_t>("landmarks");
    o.skip_dead_ends = in.get_bool("dead ends");
    const bool origin = in.get_bool("origin");
    const double lat = in.get<double>("origin"), lon = in.get<double>("origin");
    if (origin) build.origin = model::GeoPoint{lat, lon};
    build.default_floor_height = in.get<double>("floor height");
}

void put_query_options(BinaryWriter& out, const PlannerOptions& o) {
    out.put_bool(o.refine);
    out.put(o.snap_distance_m);
    out.put_bool(o.lazy_joins);
    out.put_bool(o.funnel);
}

void get_query_options(BinaryReader& in, PlannerOptions& o) {
    o.refine = in.get_bool("refine");
    o.snap_distance_m = in.get<double>("snap distance");
    if (!(o.snap_distance_m >= 0.0 && o.snap_distance_m < 1e3)) in.fail("snap distance out of range");
    o.lazy_joins = in.get_bool("lazy joins");
    o.funnel = in.get_bool("funnel");
}

}  // namespace

void put_info_section(BinaryWriter& out, const PreparedInfo& info) {
    out.put_string(info.osmag_version);
    out.put_string(info.source_path);
    out.put(info.source_size);
    out.put(info.source_checksum);
    out.put(info.options_checksum);
    put_profile(out, info.profile);
    put_precompute(out, info.options, info.build);
    put_query_options(out, info.options);
}

void get_info_section(BinaryReader& in, PreparedInfo& info) {
    info.osmag_version = in.get_string("osmag version");
    info.source_path = in.get_string("source path");
    info.source_size = in.get<std::uint64_t>("source size");
    info.source_checksum = in.get<std::uint64_t>("source checksum");
    info.options_checksum = in.get<std::uint64_t>("options checksum");
    info.profile = get_profile(in);
    get_precompute(in, info.options, info.build);
    get_query_options(in, info.options);
}

// The document as cost models read it: each way's id, tags and line, in order (Area::way
// and Passage::way index them).
void put_document_section(BinaryWriter& out, const io::Document& document) {
    out.put_string(document.source_name);
    out.put_count(document.ways.size());
    for (const auto& way : document.ways) {
        out.put(way.id);
        out.put<std::int32_t>(way.line);
        out.put_string(way.tags.packed());  // as held: read back in one block
    }
}

std::size_t read_document_header(BinaryReader& in, io::Document& document) {
    document.source_name = in.get_string("source name");
    return in.get_count("ways", 16);
}

void read_document_ways(BinaryReader& in, io::Document& document, std::size_t count) {
    reserve_huge(document.ways, count);
    document.ways.resize(count);
    // In place, the tag blocks are viewed in the file (a list copies its block to change it).
    std::optional<io::TagBlockViewer> viewer;
    if (in.keeper()) viewer.emplace(in.keeper());
    for (auto& way : document.ways) {
        way.id = in.get<io::ElementId>("way id");
        way.line = in.get<std::int32_t>("way line");
        const std::size_t bytes = in.get_count("tags");
        const std::string_view block(in.get_bytes(bytes, "tags"), bytes);
        try {
            way.tags = viewer ? viewer->view(block) : io::TagList::from_packed(block);
        } catch (const std::invalid_argument& e) {
            in.fail(e.what());
        }
    }
    in.expect_end();
    document.reindex();
}

std::uint64_t prepared_options_checksum(const Profile& profile, const PlannerOptions& options,
                                        const model::BuildOptions& build) {
    BinaryWriter out;
    put_profile(out, profile);
    put_precompute(out, options, build);
    return checksum64(out.bytes().data(), out.bytes().size());
}

// --- The planner's parts ------------------------------------------------------------------

namespace {

template <class Part>
void put_section(BinaryWriter& out, const char (&tag)[5], const Part& part, const std::function<void()>& written) {
    const std::size_t opened = out.begin_section(tag);
    part.save(out);
    out.end_section(opened);
    written();
}

}  // namespace

void PlannerCore::save(BinaryWriter& out, const std::function<void()>& section_written) const {
    put_section(out, "COST", costs, section_written);
    put_section(out, "PGRF", passages, section_written);
    put_section(out, "LAND", landmarks, section_written);
    put_section(out, "HIER", hierarchy, section_written);
    put_section(out, "CELL", cells, section_written);
    const std::size_t opened = out.begin_section("STAT");
    for (const std::size_t n : {stats.leaf_areas, stats.usable_passages, stats.edges, stats.hierarchy_areas,
                                stats.boundary_pairs, stats.cell_areas})
        out.put_size(n);
    // No build times: two runs on one map give the same file (PlannerStats: a loaded
    // planner's times are 0).
    out.end_section(opened);
    section_written();
}

std::shared_ptr<costs::TraversalCosts::SharedLoad> PlannerCore::begin_costs(PreparedSections& in) {
    return costs::TraversalCosts::begin_load(in.costs, *graph);
}

void PlannerCore::finish_costs(PreparedSections& in, costs::TraversalCosts::SharedLoad& load) {
    costs.finish_load(load);
    // As build() computes them for this profile: an update() recomputes with these options.
    if (costs.options().radius != model->radius_m() || costs.options().store_paths_max_passages != stored_paths())
        in.costs.fail("cost tables computed for another robot radius than the profile's");
    passages.prepare(*graph, costs, *model, false);  // the levels are in the file
}

void PlannerCore::load_search(PreparedSections& in) {
    passages.load(in.passages);
    landmarks.load(in.landmarks, passages);
    hierarchy.load(in.hierarchy, passages);
    for (std::size_t* n : {&stats.leaf_areas, &stats.usable_passages, &stats.edges, &stats.hierarchy_areas,
                           &stats.boundary_pairs, &stats.cell_areas})
        *n = in.stats.get<std::uint64_t>("planner counts");
    in.stats.expect_end();
}

void PlannerCore::finish_load(const PreparedSections& in) {
    cells.check(in.cells, passages);
    diagnostics = passages.report_passages();
}

// --- Writing ------------------------------------------------------------------------------

namespace {

/// The file written a section at a time, so that only one section is in memory (a
/// 100,000-area campus's file is 253 MB; its largest section 66 MB), and put in place
/// atomically when finished. The payload's checksum is taken as the sections pass.
class PreparedFileWriter {
public:
    PreparedFileWriter(const std::string& path, bool overwrite) : file_(path, {overwrite}) {}
    BinaryWriter& buffer() noexcept { return buffer_; }

    /// Appends what the buffer holds (whole sections only) to the file, and empties it.
    void flush() {
        const std::string& bytes = buffer_.bytes();
        const auto written = static_cast<std::size_t>(file_.size());
        const std::size_t in_prefix = written < prepared_prefix_size ? prepared_prefix_size - written : 0;
        const std::size_t prefix = std::min(bytes.size(), in_prefix);  // not checksummed
        checksum_.update(bytes.data() + prefix, bytes.size() - prefix);
        file_.write(bytes);
        buffer_.drop_written();
    }

    /// Fills in the header's payload size and checksum, then puts the file in place.
    void finish() {
        flush();
        const std::uint64_t fields[2] = {file_.size() - prepared_prefix_size, checksum_.digest()};
        file_.write_at(16, std::string_view(reinterpret_cast<const char*>(fields), sizeof fields));
        file_.commit();
    }

private:
    io::AtomicFile file_;
    BinaryWriter buffer_;
    StreamingChecksum64 checksum_;
};

}  // namespace

void Planner::save_prepared(const std::string& path, const std::string& source_map,
                            const model::BuildOptions& build, bool overwrite) const {
    const auto* profile_model = dynamic_cast<const ProfileCostModel*>(impl_->model.get());
    if (!profile_model)
        throw PreparedError(Kind::unsupported, "only a planner on a profile's cost model can be prepared");
    PreparedInfo info;
    info.osmag_version = osmag::version;
    info.source_path = std::filesystem::absolute(source_map).lexically_normal().string();
    try {
        info.source_checksum = file_checksum(source_map, &info.source_size);
    } catch (const ArchiveError& e) {
        throw PreparedError(Kind::unreadable, e.what());
    }
    info.profile = profile_model->profile();
    info.options = impl_->options;
    info.build = build;
    info.options_checksum = prepared_options_checksum(info.profile, info.options, build);

    PreparedFileWriter file(path, overwrite);
    BinaryWriter& out = file.buffer();
    out.bytes().append(prepared_magic, sizeof prepared_magic);
    out.put(prepared_format_version);
    out.put(prepared_byte_order_mark);
    out.put<std::uint64_t>(0), out.put<std::uint64_t>(0);  // payload size and checksum: finish()
    std::size_t opened = out.begin_section("INFO");
    put_info_section(out, info);
    out.end_section(opened);
    opened = out.begin_section("DOCU");
    put_document_section(out, impl_->graph->document());
    out.end_section(opened);
    file.flush();
    opened = out.begin_section("GRPH");
    impl_->graph->save(out);
    out.end_section(opened);
    file.flush();
    opened = out.begin_section("GPAS");
    impl_->graph->save_passage_tables(out);
    out.end_section(opened);
    file.flush();
    impl_->save(out, [&file] { file.flush(); });
    file.finish();
}

}  // namespace osmag::planning
