// osmag: the command-line tool. Subcommands register themselves (command.hpp).
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "command.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/version.hpp"

#ifdef OSMAG_WITH_MIMALLOC
#include <mimalloc.h>
#endif

namespace {

// A prepared planner file is read in place (LoadPreparedOptions::in_place): truncated
// under the running command, its mapping faults with SIGBUS. Said, then exit 2, rather than
// a bare "Bus error". Only async-signal-safe calls.
extern "C" void on_bus_error(int) {
    static const char message[] =
        "osmag: fatal: a mapped input file was truncated while in use (SIGBUS); do not rewrite a "
        "prepared planner file in place while a command reads it (copy beside it, then mv)\n";
    const ssize_t written = ::write(STDERR_FILENO, message, sizeof message - 1);
    (void)written;
    ::_exit(2);
}

void report_bus_errors() {
    struct sigaction action {};
    action.sa_handler = on_bus_error;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGBUS, &action, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
    report_bus_errors();
#ifdef OSMAG_WITH_MIMALLOC
    // A big map is hundreds of MB in small pieces: 2 MiB (transparent huge) pages cut the
    // page faults that dominated loading one. mimalloc has read its options from the
    // environment by now, so MIMALLOC_LARGE_OS_PAGES, when set, is left to decide.
    if (!std::getenv("MIMALLOC_LARGE_OS_PAGES")) mi_option_enable(mi_option_large_os_pages);
#endif
    using namespace osmag::cli;
    CLI::App app{"osmag: exact-geometry engine for osmAG area-graph maps", "osmag"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("osmag ") + osmag::version);
    app.footer("Exit codes: 0 ok, 1 data problem, 2 usage or fatal error.\n"
               "Run 'osmag COMMAND -h' for a command's options.");

    auto& registry = command_registry();
    std::sort(registry.begin(), registry.end(),
              [](const CommandInfo& a, const CommandInfo& b) { return a.order < b.order; });
    std::vector<std::pair<CLI::App*, std::function<int()>>> runners;
    for (auto& command : registry) {
        CLI::App* sub = app.add_subcommand(command.name, command.description);
        runners.emplace_back(sub, command.setup(*sub));
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return exit_fatal;
    }

    for (auto& [sub, run] : runners) {
        if (!sub->parsed()) continue;
        try {
            return run();
        } catch (const osmag::io::ReadError& e) {
            std::cerr << "osmag: " << e.what() << '\n';
            return exit_fatal;
        } catch (const osmag::io::WriteError& e) {
            std::cerr << "osmag: " << e.what() << '\n';
            return exit_fatal;
        } catch (const CLI::Error& e) {
            std::cerr << "osmag " << sub->get_name() << ": " << e.what() << '\n';
            return exit_fatal;
        } catch (const std::exception& e) {
            std::cerr << "osmag " << sub->get_name() << ": fatal: " << e.what() << '\n';
            return exit_fatal;
        }
    }
    return exit_fatal;
}
