// Reading the prepared planner file: the file mapped once, the header checked (magic,
// version, byte order, size, payload checksum), the INFO section checked against what
// the caller asks for (source map, profile, options), then the sections in order.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>
#include <optional>
#include <vector>

#include "osmag/core/binary.hpp"
#include "osmag/planning/prepared.hpp"
#include "planner_core.hpp"
#include "prepared_format.hpp"

namespace osmag::planning {

/// A read-only mapping of a whole file (MAP_POPULATE: read in one pass), or bytes in
/// memory that it does not own.
class MappedFile {
public:
    MappedFile(const char* data, std::size_t size) : data_(data), size_(size), owned_(false) {}
    /// `populate`: read the whole file in now (MAP_POPULATE), for a reader of all of it.
    MappedFile(const std::string& path, bool populate) {
        const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) throw PreparedError(PreparedError::Kind::unreadable, path + ": " + std::strerror(errno));
        struct stat st {};
        if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
            ::close(fd);
            throw PreparedError(PreparedError::Kind::unreadable, path + ": not a regular file");
        }
        size_ = static_cast<std::size_t>(st.st_size);
        if (size_ > 0) {
            void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | (populate ? MAP_POPULATE : 0), fd, 0);
            if (p == MAP_FAILED) {
                ::close(fd);
                throw PreparedError(PreparedError::Kind::unreadable, path + ": cannot be mapped: " + std::strerror(errno));
            }
            data_ = static_cast<const char*>(p);
        }
        ::close(fd);
    }
    ~MappedFile() {
        if (data_ && owned_) ::munmap(const_cast<char*>(data_), size_);
    }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    const char* data() const noexcept { return data_; }
    std::size_t size() const noexcept { return size_; }
    /// Drops the pages wholly inside what `section` read from memory (they are the page
    /// cache's: reading them again would fault them back in), so that the mapping and
    /// the structures read from it are not both resident at the peak.
    void release(const BinaryReader& section) const {
        if (!owned_) return;
        const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
        const auto begin = reinterpret_cast<std::uintptr_t>(section.data());
        const auto first = (begin + page - 1) / page * page, last = (begin + section.size()) / page * page;
        if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_DONTNEED);
    }

private:
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    bool owned_ = true;
};


/// Planner's friend: the load itself (Planner::load_prepared, load_prepared_bytes).
/// `keeper`, when not null, keeps `file` mapped: the planner's largest tables then view it
/// (LoadPreparedOptions::in_place).
struct PreparedLoader {
    static PreparedPlanner load(const MappedFile& file, const std::shared_ptr<const void>& keeper,
                                const std::string& path, const LoadPreparedOptions& options);
};

namespace {

/// What either thread does once its own part is done (PreparedLoader::load), each part
/// taken by the thread that is free first (which one varies from run to run with what the
/// machine's memory costs): the payload's checksum (first: it brings back the pages of
/// the sections already read, best while little has been copied from them), the document's
/// ways, the areas' sizes and boxes for the point index (once the graph is read), the cells,
/// the source map's checksum, a share of the cost tables, then the point index; and before
/// each, a share of the cost tables if their load has begun: the first thread waits for
/// those.
struct LateParts {
    const MappedFile& file;
    const std::string& path;
    const LoadPreparedOptions& options;
    const std::string& source;  ///< the source map to checksum, or empty
    PreparedPlanner& out;
    PlannerCore& core;
    BinaryReader& document;
    std::size_t way_count;  ///< DOCU's header
    BinaryReader& cells;
    /// The cost tables' load once the first thread has begun it (null if it failed first).
    std::shared_future<std::shared_ptr<costs::TraversalCosts::SharedLoad>> costs_begun;
    std::atomic<int> next{0};
    std::atomic<bool> stop{false};  ///< set when a part fails or finds damage: the load is lost

    enum Verdict { unchecked, matched, mismatched };
    std::atomic<int> payload{unchecked};  ///< the payload's checksum
    // Written by the thread that checks the source map, read after the join.
    bool source_checked = false;
    std::exception_ptr source_failed = nullptr;

    /// Set once the areas are measured for the point index (or that part failed).
    std::promise<void> measures{};
    std::shared_future<void> measured = measures.get_future().share();

    enum Part {
        payload_checksum, ways, area_measures, cell_tables, source_checksum, cost_share, point_index, part_count
    };

    /// Takes parts until none is left. `index_here()` says whether the point index is
    /// built here, once the cost tables are read (the second thread waits for them).
    template <class IndexHere>
    void take(IndexHere index_here) {
        for (int k = 0; !stop && (help_with_costs(false), k = next.fetch_add(1)) < part_count;) {
            if (k == payload_checksum) {
                check_payload();
            } else if (k == ways) {
                read_document_ways(document, out.map->document, way_count);
                if (!document.keeper()) release(document);  // else the tags are viewed in place
            } else if (k == area_measures) {
                measure_areas();
            } else if (k == cell_tables) {
                core.cells.read(cells);
                if (!cells.keeper()) release(cells);  // else viewed in place
            } else if (k == source_checksum) {
                check_source_map();
            } else if (k == cost_share) {
                help_with_costs(true);
            } else if (index_here()) {
                measured.get();  // here or on the other thread
                core.locator.index(core.passages);
            }
        }
    }

    /// Reads the cost tables' chunks no thread has taken yet, if their load has begun
    /// (`wait`: once it has).
    void help_with_costs(bool wait) {
        if (!wait && costs_begun.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
        if (const auto& load = costs_begun.get()) costs::TraversalCosts::read_chunks(*load);
    }
    void check_payload();
    void check_source_map() noexcept;
    /// The point index's measures of the areas, on a map whose index is built here.
    void measure_areas();
    /// Gives back the pages of a section that is read (MappedFile::release), and again
    /// after the payload's checksum, which reads every page: so that they are not resident
    /// twice (read into the planner and mapped) at the peak, whichever comes first.
    void release(const BinaryReader& section);
    std::mutex released_mutex{};
    std::vector<const BinaryReader*> released{};  ///< guarded by released_mutex
    /// After the join: the checksums' verdicts, the payload's first (each checked now if
    /// no part got to it: damage is reported as the checksum's, whatever it caused).
    void report_checks();
};

/// What the loader's second thread reads (PreparedLoader::load): the graph's passage
/// tables first on a large map (the first thread's graph waits for them), then the late
/// parts.
struct BesideLoad {
    const MappedFile& file;
    std::size_t way_count;
    BinaryReader& passage_tables;
    LateParts& late;
    /// Set on every path when `read_passages`: the graph's load waits for it.
    std::promise<model::AreaGraph::PassageTables>& passages_read;
    bool read_passages;

    void run(std::future<bool> tables_read);
};

}  // namespace

namespace {

using Kind = PreparedError::Kind;

/// From this many areas the point index is built beside the search tables (PreparedLoader).
constexpr std::size_t locate_beside_areas = 10000;
/// From a passage section this large it is read beside the areas; a smaller one (the real
/// map's: 166 KB) costs less to read than to wait for from the second thread.
constexpr std::size_t passages_beside_bytes = std::size_t{1} << 20;

template <class T>
T read_at(const char* data, std::size_t offset) {
    T value;
    std::memcpy(&value, data + offset, sizeof value);
    return value;
}

/// The prefix checked; returns the payload's size.
std::uint64_t check_prefix(const std::string& path, const char* data, std::size_t size) {
    if (size < sizeof prepared_magic || std::memcmp(data, prepared_magic, sizeof prepared_magic) != 0)
        throw PreparedError(Kind::not_prepared, path + ": not a prepared planner file (run osmag prepare MAP)");
    if (size < prepared_prefix_size) throw PreparedError(Kind::truncated, path + ": truncated in the header");
    const auto version = read_at<std::uint32_t>(data, 8);
    if (read_at<std::uint32_t>(data, 12) != prepared_byte_order_mark)
        throw PreparedError(Kind::version, path + ": written on a machine of another byte order; run osmag prepare again");
    if (version != prepared_format_version)
        throw PreparedError(Kind::version, path + ": prepared file format " + std::to_string(version) +
                                               ", this osmag reads format " + std::to_string(prepared_format_version) +
                                               "; run osmag prepare again");
    const auto payload = read_at<std::uint64_t>(data, 16);
    if (payload > size - prepared_prefix_size)
        throw PreparedError(Kind::truncated, path + ": truncated: " + std::to_string(size) + " bytes, the header says " +
                                                 std::to_string(prepared_prefix_size + payload) + "; run osmag prepare again");
    if (payload < size - prepared_prefix_size)
        throw PreparedError(Kind::corrupt, path + ": " + std::to_string(size - prepared_prefix_size - payload) +
                                               " bytes after the end the header gives");
    return payload;
}

std::string hex(std::uint64_t value) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
    return text;
}

void check_source(const std::string& path, const PreparedInfo& info, const std::string& source_map) {
    std::uint64_t size = 0, checksum = 0;
    try {
        checksum = file_checksum(source_map, &size);
    } catch (const ArchiveError& e) {
        throw PreparedError(Kind::unreadable, e.what());
    }
    if (size != info.source_size || checksum != info.source_checksum)
        throw PreparedError(Kind::stale, path + " is stale: " + source_map + " changed since it was prepared (XXH3 " +
                                             hex(checksum) + ", prepared from " + hex(info.source_checksum) +
                                             "); run osmag prepare again");
}

void check_request(const std::string& path, const PreparedInfo& info, const LoadPreparedOptions& request) {
    const Profile& profile = request.profile ? *request.profile : info.profile;
    const PlannerOptions& options = request.expect_options ? *request.expect_options : info.options;
    if (prepared_options_checksum(profile, options, info.build) == info.options_checksum) return;
    const bool same_profile = prepared_options_checksum(profile, info.options, info.build) == info.options_checksum;
    throw PreparedError(Kind::mismatch,
                        path + " was prepared " +
                            (same_profile ? std::string("with other planner options (hierarchy, landmarks, dead ends)")
                                          : "for profile '" + info.profile.name + "', not for '" + profile.name +
                                                "' (or its fields differ)") +
                            "; run osmag prepare with the profile and options to use");
}

/// A reader over the payload (after the prefix, which is checked).
BinaryReader payload_reader(const std::string& path, const MappedFile& file,
                            const std::shared_ptr<const void>& keeper = nullptr) {
    check_prefix(path, file.data(), file.size());
    return BinaryReader(file.data() + prepared_prefix_size, file.size() - prepared_prefix_size, path,
                        prepared_prefix_size, keeper);
}

PreparedInfo parse_info(const MappedFile& file, BinaryReader& payload) {
    PreparedInfo info;
    info.payload_size = read_at<std::uint64_t>(file.data(), 16);
    info.payload_checksum = read_at<std::uint64_t>(file.data(), 24);
    try {
        BinaryReader in = payload.section("INFO");
        get_info_section(in, info);
        in.expect_end();
    } catch (const ArchiveError& e) {
        throw PreparedError(Kind::corrupt, std::string(e.what()) + "; run osmag prepare again");
    }
    return info;
}

std::string source_to_check(const PreparedInfo& info, const LoadPreparedOptions& options) {
    if (!options.source_map.empty()) return options.source_map;
    std::error_code error;
    if (options.check_recorded_source && std::filesystem::is_regular_file(info.source_path, error))
        return info.source_path;
    return {};
}

PlannerOptions loaded_options(const PreparedInfo& info, const LoadPreparedOptions& options) {
    PlannerOptions o = info.options;
    if (const auto& q = options.query_options) {
        o.refine = q->refine;
        o.snap_distance_m = q->snap_distance_m;
        o.lazy_joins = q->lazy_joins;
        o.funnel = q->funnel;
        o.threads = q->threads;
    }
    return o;
}

/// What went wrong while reading, as a PreparedError.
[[noreturn]] void rethrow_prepared(const std::exception_ptr& error, const std::string& path) {
    try {
        std::rethrow_exception(error);
    } catch (const PreparedError&) {
        throw;
    } catch (const ArchiveError& e) {
        throw PreparedError(Kind::corrupt, std::string(e.what()) + "; run osmag prepare again");
    } catch (const ProfileError& e) {
        throw PreparedError(Kind::corrupt, path + ": its profile is invalid: " + e.what());
    }
}

/// The payload's sections, in the order they are written.
struct PayloadSections {
    BinaryReader document, graph, passage_tables;
    PreparedSections rest;
};

PayloadSections open_sections(BinaryReader& payload) {
    PayloadSections s{payload.section("DOCU"), payload.section("GRPH"), payload.section("GPAS"),
                      PreparedSections{payload.section("COST"), payload.section("PGRF"), payload.section("LAND"),
                                       payload.section("HIER"), payload.section("CELL"), payload.section("STAT")}};
    payload.expect_end();
    return s;
}

/// After the first thread's part: the second's joined, the checksums' verdicts, the
/// second's failure, the request checked, the first's failure, then what needs both parts.
void join_and_finish(std::future<void>& side, const std::exception_ptr& failed, LateParts& late,
                     const PreparedSections& sections, bool build_locator) {
    const std::string& path = late.path;
    std::exception_ptr side_failed;
    try {
        side.get();
    } catch (...) {
        side_failed = std::current_exception();
    }
    late.report_checks();
    if (side_failed) rethrow_prepared(side_failed, path);
    const PreparedPlanner& out = late.out;
    const LoadPreparedOptions& options = late.options;
    PlannerCore& core = late.core;
    // Known good now (checksum, source): a mismatch is the profile's, not damage's.
    check_request(path, out.info, options);
    if (failed) rethrow_prepared(failed, path);
    try {
        if (build_locator) core.locator.build(core.passages);
        core.finish_load(sections);
    } catch (...) {
        rethrow_prepared(std::current_exception(), path);
    }
}

}  // namespace

bool is_prepared_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char head[sizeof prepared_magic] = {};
    return in.read(head, sizeof head) && std::memcmp(head, prepared_magic, sizeof prepared_magic) == 0;
}

PreparedInfo read_prepared_info(const std::string& path) {
    const MappedFile file(path, false);
    BinaryReader payload = payload_reader(path, file);
    return parse_info(file, payload);
}

Planner::Planner() : impl_(std::make_unique<Impl>()) {}

PreparedPlanner Planner::load_prepared(const std::string& path) { return load_prepared(path, {}); }

PreparedPlanner Planner::load_prepared(const std::string& path, const LoadPreparedOptions& options) {
    const auto file = std::make_shared<const MappedFile>(path, true);
    return PreparedLoader::load(*file, options.in_place ? file : nullptr, path, options);
}

PreparedPlanner Planner::load_prepared_bytes(std::string_view bytes, const std::string& name,
                                             const LoadPreparedOptions& options) {
    const MappedFile file(bytes.data(), bytes.size());
    return PreparedLoader::load(file, nullptr, name, options);
}

void LateParts::check_payload() {
    if (!options.verify_checksum) {  // taken as matched: no page read, none to give back
        payload = matched;
        return;
    }
    const char* bytes = file.data() + prepared_prefix_size;
    const bool damaged = checksum64(bytes, out.info.payload_size) != out.info.payload_checksum;
    payload = damaged ? mismatched : matched;
    if (damaged) stop = true;
    const std::lock_guard<std::mutex> lock(released_mutex);
    for (const BinaryReader* section : released) file.release(*section);
}

void LateParts::release(const BinaryReader& section) {
    const std::lock_guard<std::mutex> lock(released_mutex);
    file.release(section);
    released.push_back(&section);
}

void LateParts::measure_areas() {
    try {
        // The graph is read once the cost tables' load has begun (null: it failed first).
        if (costs_begun.get() && out.map->graph.areas().size() >= locate_beside_areas)
            core.locator.measure(out.map->graph);
        measures.set_value();
    } catch (...) {
        measures.set_exception(std::current_exception());
        throw;
    }
}

void LateParts::check_source_map() noexcept {
    try {
        if (!source.empty()) check_source(path, out.info, source);
    } catch (...) {
        source_failed = std::current_exception();
        stop = true;
    }
    source_checked = true;
}

void LateParts::report_checks() {
    if (payload == unchecked) check_payload();
    if (payload == mismatched)
        throw PreparedError(Kind::corrupt, path + ": checksum mismatch (the file is corrupt); run osmag prepare again");
    if (!source_checked) check_source_map();
    if (source_failed) std::rethrow_exception(source_failed);
}

void BesideLoad::run(std::future<bool> tables_read) {
    const HugePageAdvice side_advice(late.options.huge_pages);
    if (read_passages) {
        try {
            passages_read.set_value(model::AreaGraph::read_passage_tables(passage_tables, way_count));
            late.release(passage_tables);
        } catch (...) {
            passages_read.set_exception(std::current_exception());
            throw;  // reported after the checksums (LateParts::report_checks)
        }
    }
    late.take([&tables_read] { return tables_read.get(); });
}

// The graph and the search tables are read on this thread; beside them, on a second one,
// the graph's passages and node tables (first: the graph waits for them). Then both take
// the late parts (LateParts: the checksums, the ways, the cells, the cost tables' chunks
// this thread has not taken yet and, once the cost tables are read, the point index).
// Every section is checked on its own (bounds, indices), so reading before the checksum
// is known is safe; a checksum mismatch is reported in preference to what it caused.
PreparedPlanner PreparedLoader::load(const MappedFile& file, const std::shared_ptr<const void>& keeper,
                                     const std::string& path, const LoadPreparedOptions& options) {
    const HugePageAdvice advice(options.huge_pages);
    BinaryReader payload = payload_reader(path, file, keeper);
    PreparedPlanner out;
    out.info = parse_info(file, payload);
    const std::string source = source_to_check(out.info, options);
    out.source_checked = !source.empty();
    out.map = std::make_unique<model::Map>();
    out.map->path = path;
    Planner planner;
    PlannerCore& core = *planner.impl_;
    std::optional<PayloadSections> opened;
    std::size_t way_count = 0;
    try {
        opened.emplace(open_sections(payload));
        way_count = read_document_header(opened->document, out.map->document);
        core.graph = &out.map->graph;
        core.model = make_cost_model(out.info.profile);
        core.options = loaded_options(out.info, options);
    } catch (...) {
        rethrow_prepared(std::current_exception(), path);
    }
    BinaryReader &document = opened->document, &graph = opened->graph, &passage_tables = opened->passage_tables;
    PreparedSections& sections = opened->rest;
    // Set once on every path, so the side never waits forever: true when the tables are
    // read and the map is large enough for the point index to be worth a hand-over (on a
    // small map the hand-over costs more than the index: about 0.1 ms of the real map's 0.8).
    std::promise<bool> locate_beside;
    bool located_beside = false;
    std::promise<model::AreaGraph::PassageTables> passages_read;
    auto passages_future = passages_read.get_future();
    const bool passages_beside = passage_tables.size() >= passages_beside_bytes;
    std::promise<std::shared_ptr<costs::TraversalCosts::SharedLoad>> costs_begun;
    LateParts late{file,     path,      options, source, out, core, document, way_count, sections.cells,
                   costs_begun.get_future().share()};
    BesideLoad beside{file, way_count, passage_tables, late, passages_read, passages_beside};
    auto side = std::async(std::launch::async, [&beside, &late, tables = locate_beside.get_future()]() mutable {
        try {
            beside.run(std::move(tables));
        } catch (...) {
            late.stop = true;
            throw;
        }
    });
    std::exception_ptr failed;
    try {
        out.map->graph = model::AreaGraph::load(graph, out.map->document, way_count, [&] {
            if (passages_beside) return passages_future.get();
            auto tables = model::AreaGraph::read_passage_tables(passage_tables, way_count);
            late.release(passage_tables);
            return tables;
        });
        late.release(graph);
        const auto cost_load = core.begin_costs(sections);
        costs_begun.set_value(cost_load);
        costs::TraversalCosts::read_chunks(*cost_load);
        core.finish_costs(sections, *cost_load);
        if (!keeper) late.release(sections.costs);  // else the matrices are viewed in place
        located_beside = out.map->graph.areas().size() >= locate_beside_areas;  // as measure_areas()
        locate_beside.set_value(located_beside);
        core.load_search(sections);
        if (!keeper) late.release(sections.passages);  // else the edges are viewed in place
        late.take([located_beside] { return located_beside; });
    } catch (...) {
        late.stop = true;
        failed = std::current_exception();
        try {
            locate_beside.set_value(false);
        } catch (const std::future_error&) {  // already set: load_search or a late part failed
        }
        try {
            costs_begun.set_value(nullptr);
        } catch (const std::future_error&) {  // already set: the cost tables or later failed
        }
    }
    join_and_finish(side, failed, late, sections, !located_beside);
    out.planner = std::make_unique<Planner>(std::move(planner));
    return out;
}

}  // namespace osmag::planning
