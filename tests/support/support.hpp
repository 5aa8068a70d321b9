// Test support shared by every test program: where the data lives, running the CLI.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace osmag::test {

/// Path of a real map in ../shared/data/real (or $OSMAG_REAL_DATA), or nullopt when that
/// folder is absent. Tests that need it call REAL_MAP_OR_SKIP.
std::optional<std::string> real_map(const std::string& file_name);
/// Path of a file in the project's data/ folder.
std::string data_file(const std::string& file_name);
/// Path of a file in tests/fixtures/.
std::string fixture(const std::string& file_name);
/// A fresh empty folder under the build tree, unique per call.
std::string temp_dir();
std::string read_text(const std::string& path);
void write_text(const std::string& path, const std::string& text);
/// Runs `body` with stderr (file descriptor 2) redirected to a file and returns what was
/// written to it; an exception from `body` is passed on after stderr is restored.
std::string stderr_of(const std::function<void()>& body);
/// An OSM map with a root node at (31, 121) and one room (level 1) whose ring is a regular
/// polygon of `vertices` nodes around (lat0, lon0), radius_deg in degrees.
std::string regular_polygon_room_xml(int vertices, double lat0, double lon0, double radius_deg);

struct CliResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};
/// Runs build/bin/osmag with `args` (each passed as one argument, no shell), stdin from
/// /dev/null, and captures stdout, stderr and the exit code.
CliResult run_cli(const std::vector<std::string>& args);

}  // namespace osmag::test

/// Declares `path` as the real map's path, or marks the test as skipped (with a message)
/// and returns when ../shared/data/real is absent.
#define REAL_MAP_OR_SKIP(path, name)                                                        \
    const auto path##_optional = ::osmag::test::real_map(name);                             \
    if (!path##_optional) {                                                                 \
        WARN("SKIPPED: real map " << (name) << " not found (../shared/data/real absent)");  \
        SUCCEED("skipped");                                                                 \
        return;                                                                             \
    }                                                                                       \
    const std::string path = *path##_optional
