// Test support shared by every test program: where the data lives, running the CLI.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace osmag::test {

/// Path of a real map in the real-data folder (CMake option OSMAG_REAL_DATA_DIR, default
/// ../shared/data/real; $OSMAG_REAL_DATA overrides it), or nullopt when the file is absent.
/// Tests that need it call REAL_MAP_OR_SKIP.
std::optional<std::string> real_map(const std::string& file_name);
/// Whether `program` is found on PATH (osmium, xmllint, ogrinfo …). Tests that need one
/// call TOOL_OR_SKIP.
bool have_tool(const std::string& program);

/// Exit code of a test program that skipped a test case and failed none; ctest reports it
/// as skipped (SKIP_RETURN_CODE in tests/CMakeLists.txt). Catch2 v2 has no skip of its own.
constexpr int skip_exit_code = 77;
/// Records that the running test case is skipped (printed on stderr with the reason); the
/// test program then exits with skip_exit_code unless a test failed (tests/main.cpp).
void mark_skipped(const std::string& reason);
/// Whether mark_skipped was called in this process.
bool any_skipped();
/// Path of a file in the project's data/ folder.
std::string data_file(const std::string& file_name);
/// Path of a file in tests/fixtures/.
std::string fixture(const std::string& file_name);
/// A fresh empty folder under the build tree, unique per call.
std::string temp_dir();
std::string read_text(const std::string& path);
/// The names of the entries of folder `dir`, sorted.
std::vector<std::string> entries(const std::string& dir);
/// Runs `body` with the file size limit (RLIMIT_FSIZE) set to `bytes` and SIGXFSZ ignored,
/// so that write(2) fails with EFBIG instead of killing the process; both are restored
/// afterwards (also when `body` throws). Processes started by `body` inherit the limit.
void with_file_size_limit(unsigned long bytes, const std::function<void()>& body);
void write_text(const std::string& path, const std::string& text);
/// Runs `body` with stderr (file descriptor 2) redirected to a file and returns what was
/// written to it; an exception from `body` is passed on after stderr is restored.
std::string stderr_of(const std::function<void()>& body);

struct CliResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};
/// Runs build/bin/osmag with `args` (each passed as one argument, no shell), stdin from
/// /dev/null, and captures stdout, stderr and the exit code.
CliResult run_cli(const std::vector<std::string>& args);
/// Starts build/bin/osmag with `args`, stdin from /dev/null, stdout and stderr into the
/// files at those paths, and returns its process id without waiting (the caller waits).
int start_cli(const std::vector<std::string>& args, const std::string& out_path, const std::string& err_path);

}  // namespace osmag::test

/// Marks the running test case as skipped and returns from it. The SUCCEED keeps Catch2's
/// --warn NoAssertions from failing it; the exit code (skip_exit_code) tells ctest.
#define OSMAG_SKIP_TEST(reason)                  \
    do {                                         \
        ::osmag::test::mark_skipped(reason);     \
        SUCCEED("skipped");                      \
        return;                                  \
    } while (false)

/// Declares `path` as the real map's path, or skips the test case when the file is absent.
#define REAL_MAP_OR_SKIP(path, name)                                                        \
    const auto path##_optional = ::osmag::test::real_map(name);                             \
    if (!path##_optional) OSMAG_SKIP_TEST(std::string("real map ") + (name) + " not found"); \
    const std::string path = *path##_optional

/// Skips the test case when `program` is not on PATH; `package` is the Debian package.
#define TOOL_OR_SKIP(program, package)                                                       \
    if (!::osmag::test::have_tool(program))                                                  \
    OSMAG_SKIP_TEST(std::string(program) + " (" + (package) + ") is not installed")
