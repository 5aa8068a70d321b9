// osmag.Planner: routes on a map for a robot profile. plan() and plan_many() release the
// GIL; the C++ planner's plan() is reentrant, so Python threads and plan_many's worker
// threads query one planner at once. block() / unblock() need the planner to themselves:
// a shared mutex makes them wait for running queries (and queries wait for them), so no
// Python caller can race a query against a closure.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <shared_mutex>
#include <system_error>
#include <thread>

#include "osmag/planning/prepared.hpp"
#include "osmag/planning/profile.hpp"
#include "planner.hpp"

namespace osmag::python {
namespace {

planning::Profile profile_argument(const py::handle& profile) {
    if (py::isinstance<py::dict>(profile)) {
        const auto text = py::module_::import("json").attr("dumps")(profile).cast<std::string>();
        return planning::parse_profile(text, "<dict>");
    }
    return planning::resolve_profile(path_argument(profile, "profile"));
}

std::unique_ptr<PlannerBinding> make_planner(const std::shared_ptr<model::Map>& map, const py::object& profile,
                                             bool hierarchy, bool refine, double snap_distance_m) {
    if (!map) throw py::type_error("Planner needs a Map");
    if (!(snap_distance_m >= 0) || !std::isfinite(snap_distance_m))
        throw py::value_error("snap_distance_m must be a finite number >= 0");
    auto binding = std::make_unique<PlannerBinding>();
    binding->map = map;
    const auto chosen = profile_argument(profile);
    binding->profile_name = chosen.name;
    planning::PlannerOptions options;
    options.hierarchy = hierarchy;
    options.refine = refine;
    options.snap_distance_m = snap_distance_m;
    py::gil_scoped_release release;
    binding->planner = std::make_unique<planning::Planner>(map->graph, planning::make_cost_model(chosen), options);
    return binding;
}

// Planner.save_prepared / Planner.load_prepared: the prepared planner file (osmag prepare).
void save_prepared(const PlannerBinding& self, const py::handle& path, bool overwrite) {
    const std::string target = path_argument(path);
    py::gil_scoped_release release;
    std::shared_lock<std::shared_mutex> lock(self.mutex);
    self.planner->save_prepared(target, self.map->path, {}, overwrite);
}

std::unique_ptr<PlannerBinding> load_prepared(const py::handle& path, const py::object& profile, bool refine,
                                              double snap_distance_m, bool check_source, bool huge_pages,
                                              bool in_place) {
    if (!(snap_distance_m >= 0) || !std::isfinite(snap_distance_m))
        throw py::value_error("snap_distance_m must be a finite number >= 0");
    planning::LoadPreparedOptions options;
    options.check_recorded_source = check_source;
    options.huge_pages = huge_pages;
    options.in_place = in_place;
    if (!profile.is_none()) options.profile = profile_argument(profile);
    options.query_options = planning::PlannerOptions{};
    options.query_options->refine = refine;
    options.query_options->snap_distance_m = snap_distance_m;
    const std::string file = path_argument(path);
    auto binding = std::make_unique<PlannerBinding>();
    py::gil_scoped_release release;
    auto prepared = planning::Planner::load_prepared(file, options);
    binding->map = std::move(prepared.map);
    binding->profile_name = prepared.info.profile.name;
    binding->planner = std::move(prepared.planner);
    return binding;
}

planning::SearchMode search_mode(bool flat) { return flat ? planning::SearchMode::flat : planning::SearchMode::hierarchical; }

py::object plan(const PlannerBinding& self, const py::handle& start, const py::handle& goal, bool latlon, bool flat) {
    const auto from = place(place_argument(*self.map, start, latlon, "start"));
    const auto to = place(place_argument(*self.map, goal, latlon, "goal"));
    RouteBinding route{self.map, {}};
    {
        py::gil_scoped_release release;
        std::shared_lock<std::shared_mutex> lock(self.mutex);
        route.result = self.planner->plan(from, to, search_mode(flat));
    }
    return py::cast(std::move(route));
}

}  // namespace

std::vector<planning::PlacePoint> places_argument(const model::Map& map, const py::handle& places, bool latlon,
                                                  const char* what) {
    const py::array any = py::array::ensure(places);
    if (!any) throw py::type_error(std::string(what) + " must be an array of shape (K, 3)");
    const char kind = any.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u')
        throw py::type_error(std::string(what) + " must hold numbers (dtype float or int), not dtype " +
                             std::string(py::str(any.dtype())));
    if (any.ndim() != 2 || any.shape(1) != 3)
        throw py::value_error(std::string(what) + " must have shape (K, 3), not " +
                              std::string(py::str(any.attr("shape"))));
    const auto numbers = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(any);
    const auto view = numbers.unchecked<2>();
    std::vector<planning::PlacePoint> result;
    result.reserve(static_cast<std::size_t>(view.shape(0)));
    for (py::ssize_t k = 0; k < view.shape(0); ++k) {
        const std::array<double, 3> row{view(k, 0), view(k, 1), view(k, 2)};
        try {
            result.push_back(place(checked_place(map, row, latlon, std::string())));
        } catch (const py::value_error& e) {
            // Named only when it fails: plan_many checks 10,000 rows in a few microseconds.
            throw py::value_error(std::string(what) + "[" + std::to_string(k) + "]" + e.what());
        }
    }
    return result;
}

namespace {

/// Runs `count` queries on `threads` threads, each taking the next index.
std::vector<planning::PlanResult> plan_in_parallel(const PlannerBinding& self,
                                                   const std::vector<planning::PlacePoint>& starts,
                                                   const std::vector<planning::PlacePoint>& goals,
                                                   planning::SearchMode mode, std::size_t threads) {
    std::vector<planning::PlanResult> results(starts.size());
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    std::shared_lock<std::shared_mutex> lock(self.mutex);
    const auto work = [&] {
        try {
            for (std::size_t k = next++; k < starts.size(); k = next++)
                results[k] = self.planner->plan(starts[k], goals[k], mode);
        } catch (...) {
            const std::lock_guard<std::mutex> guard(failure_mutex);
            if (!failure) failure = std::current_exception();
            next = starts.size();
        }
    };
    std::vector<std::thread> pool;
    try {
        for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
    } catch (const std::system_error&) {
        // The system gives no more threads: the ones started (and this one) do the work.
    }
    work();
    for (auto& thread : pool) thread.join();
    if (failure) std::rethrow_exception(failure);
    return results;
}

py::list plan_many(const PlannerBinding& self, const py::handle& starts, const py::handle& goals, bool latlon,
                   bool flat, int threads) {
    const auto from = places_argument(*self.map, starts, latlon, "starts");
    const auto to = places_argument(*self.map, goals, latlon, "goals");
    if (from.size() != to.size())
        throw py::value_error("starts and goals must have the same number of rows (" + std::to_string(from.size()) +
                              " and " + std::to_string(to.size()) + ")");
    if (threads < 0) throw py::value_error("threads must be >= 0 (0: one per core)");
    // More threads than queries, or than a few per core, only cost their start-up.
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    std::size_t workers = threads > 0 ? std::min(std::size_t(threads), 4 * cores) : cores;
    workers = std::max<std::size_t>(1, std::min(workers, from.size()));
    std::vector<planning::PlanResult> results;
    {
        py::gil_scoped_release release;
        results = plan_in_parallel(self, from, to, search_mode(flat), workers);
    }
    py::list routes;
    for (auto& result : results) routes.append(RouteBinding{self.map, std::move(result)});
    return routes;
}

// For tools/bench/python_overhead.py: the same query `repeats` times in C++, the seconds it
// took (no Python in the loop), to set against planner.plan called from Python.
double plan_loop(const PlannerBinding& self, const py::handle& start, const py::handle& goal, int repeats) {
    const auto from = place(place_argument(*self.map, start, false, "start"));
    const auto to = place(place_argument(*self.map, goal, false, "goal"));
    if (repeats < 1) throw py::value_error("repeats must be >= 1");
    py::gil_scoped_release release;
    std::shared_lock<std::shared_mutex> lock(self.mutex);
    const auto begin = std::chrono::steady_clock::now();
    for (int k = 0; k < repeats; ++k) self.planner->plan(from, to);
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - begin;
    return elapsed.count();
}

// Blocks (or unblocks) every area and passage the reference names, as Planner::block does;
// returns their refs. KeyError when nothing matches.
std::vector<std::string> set_blocked(PlannerBinding& self, const py::handle& reference, bool blocked) {
    std::string text;
    if (py::isinstance<py::int_>(reference) && !py::isinstance<py::bool_>(reference))
        text = std::string(py::str(reference));
    else
        text = text_argument(reference, "reference");
    const auto& graph = self.map->graph;
    const auto matches = graph.resolve_element(text);
    if (!matches.found()) throw py::key_error(model::describe(graph, matches));
    std::vector<std::string> refs;
    py::gil_scoped_release release;
    std::unique_lock<std::shared_mutex> lock(self.mutex);
    for (const auto area : matches.areas) {
        blocked ? self.planner->block_area(area) : self.planner->unblock_area(area);
        refs.push_back(planning::area_ref(graph, area));
    }
    for (const auto passage : matches.passages) {
        blocked ? self.planner->block_passage(passage) : self.planner->unblock_passage(passage);
        refs.push_back(planning::passage_ref(graph, passage));
    }
    return refs;
}

py::object locate(const PlannerBinding& self, const py::handle& point, bool latlon) {
    const auto at = place(place_argument(*self.map, point, latlon, "point"));
    planning::LocatedPoint located;
    {
        py::gil_scoped_release release;
        std::shared_lock<std::shared_mutex> lock(self.mutex);
        located = self.planner->locate(at);
    }
    return located.found ? area_or_none(self.map, located.area) : py::object(py::none());
}

py::dict stats_dict(const PlannerBinding& self) {
    const auto& s = self.planner->stats();
    py::dict d;
    d["leaf_areas"] = s.leaf_areas;
    d["usable_passages"] = s.usable_passages;
    d["edges"] = s.edges;
    d["hierarchy_areas"] = s.hierarchy_areas;
    d["boundary_pairs"] = s.boundary_pairs;
    d["cell_areas"] = s.cell_areas;
    d["costs_ms"] = s.costs_ms;
    d["graph_ms"] = s.graph_ms;
    d["hierarchy_ms"] = s.hierarchy_ms;
    d["cells_ms"] = s.cells_ms;
    return d;
}

}  // namespace

void bind_planner(py::module_& m) {
    py::class_<PlannerBinding> cls(m, "Planner", "Routes on a map for a robot profile (precomputed at construction).");
    cls.def(py::init(&make_planner), py::arg("map"), py::arg("profile") = "pedestrian", py::kw_only(),
             py::arg("hierarchy") = true, py::arg("refine") = true, py::arg("snap_distance_m") = 1e-4,
             "profile: a built-in name (pedestrian, wheeled, legged), a profile JSON file, or a dict of its keys.")
        .def_property_readonly("map", [](const PlannerBinding& p) { return p.map; })
        .def_property_readonly("profile", [](const PlannerBinding& p) { return p.profile_name; })
        .def_property_readonly("stats", &stats_dict)
        .def_property_readonly("diagnostics", [](const PlannerBinding& p) { return diagnostic_list(p.planner->diagnostics()); })
        .def("plan", &plan, py::arg("start"), py::arg("goal"), py::kw_only(), py::arg("latlon") = false,
             py::arg("flat") = false, "start, goal: (x, y, level), or (lat, lon, level) with latlon=True.")
        .def("plan_many", &plan_many, py::arg("starts"), py::arg("goals"), py::kw_only(), py::arg("latlon") = false,
             py::arg("flat") = false, py::arg("threads") = 0,
             "Plans row k of starts to row k of goals ((K, 3) arrays) on all cores, without the GIL.")
        .def("locate", &locate, py::arg("point"), py::kw_only(), py::arg("latlon") = false,
             "The free-space leaf area holding (x, y, level), or None.")
        .def("block", [](PlannerBinding& p, const py::handle& ref) { return set_blocked(p, ref, true); }, py::arg("ref"),
             "Closes every area and passage the reference names; returns their refs. KeyError when none.")
        .def("unblock", [](PlannerBinding& p, const py::handle& ref) { return set_blocked(p, ref, false); }, py::arg("ref"))
        .def("unblock_all", [](PlannerBinding& p) {
            py::gil_scoped_release release;
            std::unique_lock<std::shared_mutex> lock(p.mutex);
            p.planner->unblock_all();
        })
        .def("save_prepared", &save_prepared, py::arg("path"), py::kw_only(), py::arg("overwrite") = false,
             "Writes the precomputation to a prepared planner file (osmag prepare); the map's file is its source.")
        .def_static("load_prepared", &load_prepared, py::arg("path"), py::kw_only(), py::arg("profile") = py::none(),
                    py::arg("refine") = true, py::arg("snap_distance_m") = 1e-4, py::arg("check_source") = true,
                    py::arg("huge_pages") = false, py::arg("in_place") = false,
                    "A planner from a prepared file, with its map (graph and ways' tags only). profile: refuse a "
                    "file prepared for another; check_source: refuse it when the map it was prepared from changed; "
                    "huge_pages: load its tables into 2 MiB pages (LoadPreparedOptions::huge_pages); in_place: "
                    "leave the largest tables in the file's mapping (LoadPreparedOptions::in_place: the file must "
                    "then not be rewritten in place while the planner lives).")
        .def("_plan_loop", &plan_loop, py::arg("start"), py::arg("goal"), py::arg("repeats"))
        .def("__repr__", [](const PlannerBinding& p) {
            return "<osmag.Planner '" + p.profile_name + "' on '" + p.map->path + "'>";
        });
    bind_table(m, cls);
    m.def("builtin_profiles", [] { return planning::builtin_profile_names(); },
          "The names of the built-in robot profiles.");
}

}  // namespace osmag::python
