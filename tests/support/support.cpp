#include "support/support.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace osmag::test {

std::optional<std::string> real_map(const std::string& file_name) {
    const char* env = std::getenv("OSMAG_REAL_DATA");
    const fs::path dir = env ? fs::path(env) : fs::path(OSMAG_REAL_DATA_DIR);
    const fs::path path = dir / file_name;
    if (!fs::exists(path)) return std::nullopt;
    return path.string();
}

bool have_tool(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');)
        if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
    return false;
}

namespace {
std::atomic<bool> skipped{false};
}  // namespace

void mark_skipped(const std::string& reason) {
    skipped = true;
    std::fprintf(stderr, "SKIPPED: %s\n", reason.c_str());
}

bool any_skipped() { return skipped; }

std::string data_file(const std::string& file_name) { return (fs::path(OSMAG_DATA_DIR) / file_name).string(); }

std::string fixture(const std::string& file_name) {
    return (fs::path(OSMAG_FIXTURE_DIR) / file_name).string();
}

std::string temp_dir() {
    static std::atomic<int> counter{0};
    const fs::path dir = fs::path(OSMAG_BINARY_DIR) / "test-tmp" /
                         (std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir.string();
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> entries(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

void with_file_size_limit(unsigned long bytes, const std::function<void()>& body) {
    struct rlimit saved;
    if (::getrlimit(RLIMIT_FSIZE, &saved) != 0) throw std::runtime_error("getrlimit(RLIMIT_FSIZE) failed");
    const auto previous = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit limited = saved;
    limited.rlim_cur = bytes;
    if (::setrlimit(RLIMIT_FSIZE, &limited) != 0) {
        std::signal(SIGXFSZ, previous);
        throw std::runtime_error("setrlimit(RLIMIT_FSIZE) failed");
    }
    try {
        body();
    } catch (...) {
        ::setrlimit(RLIMIT_FSIZE, &saved);
        std::signal(SIGXFSZ, previous);
        throw;
    }
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
}

int start_cli(const std::vector<std::string>& args, const std::string& out_path, const std::string& err_path) {
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        const int in = ::open("/dev/null", O_RDONLY);
        const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(in, 0);
        ::dup2(out, 1);
        ::dup2(err, 2);
        std::vector<char*> argv;
        std::string program = OSMAG_CLI;
        argv.push_back(program.data());
        std::vector<std::string> copies(args);
        for (auto& a : copies) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(program.c_str(), argv.data());
        ::_exit(127);
    }
    return pid;
}

CliResult run_cli(const std::vector<std::string>& args) {
    const std::string dir = temp_dir();
    const std::string out_path = dir + "/stdout", err_path = dir + "/stderr";
    const pid_t pid = start_cli(args, out_path, err_path);
    int status = 0;
    ::waitpid(pid, &status, 0);
    CliResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result.out = read_text(out_path);
    result.err = read_text(err_path);
    fs::remove_all(dir);
    return result;
}

std::string stderr_of(const std::function<void()>& body) {
    const std::string path = temp_dir() + "/stderr";
    const int saved = ::dup(2);
    const int file = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(file, 2);
    ::close(file);
    try {
        body();
    } catch (...) {
        ::dup2(saved, 2);
        ::close(saved);
        throw;
    }
    ::dup2(saved, 2);
    ::close(saved);
    return read_text(path);
}

}  // namespace osmag::test
