// osmag prepare, and plan / table on its file: the same answers as from the XML, the
// file's own profile unless another is named (then refused), a stale file refused, a
// missing source map warned about, the output never overwritten without -O; a bus error
// (a prepared file truncated under a command) reported, exit 2.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/support.hpp"

using osmag::test::run_cli;

namespace {

struct Prepared {
    std::string dir = osmag::test::temp_dir();
    std::string map = dir + "/campus.osm";
    std::string file = dir + "/campus.osmagp";
    Prepared(const std::string& profile = "pedestrian") {
        std::filesystem::copy_file(osmag::test::data_file("campus.osm"), map);
        const auto r = run_cli({"prepare", map, "-o", file, "--profile", profile});
        REQUIRE(r.exit_code == 0);
        CHECK(r.out.empty());
        CHECK(r.err.find("osmag prepare: " + file + " (profile " + profile + "): ") == 0);
    }
};

}  // namespace

TEST_CASE("osmag prepare: plan answers as from the XML", "[planning][prepared][cli]") {
    const Prepared p;
    for (const char* profile : {"", "pedestrian"}) {
        INFO("profile '" << profile << "'");
        std::vector<std::string> args{"plan", p.file, "--from", "2,2,1", "--to", "58,10,2", "--json"};
        if (*profile) args.insert(args.end(), {"--profile", profile});
        const auto from_file = run_cli(args);
        const auto from_xml = run_cli({"plan", p.map, "--from", "2,2,1", "--to", "58,10,2", "--json"});
        REQUIRE(from_file.exit_code == 0);
        CHECK(from_file.err.empty());
        CHECK(from_file.out == from_xml.out);
        CHECK(nlohmann::json::parse(from_file.out)["found"] == true);
    }
    // --flat and --no-refine are query options: the same file serves them.
    const auto flat = run_cli({"plan", p.file, "--from", "2,2,1", "--to", "58,10,2", "--json", "--flat", "--no-refine"});
    const auto flat_xml = run_cli({"plan", p.map, "--from", "2,2,1", "--to", "58,10,2", "--json", "--flat", "--no-refine"});
    REQUIRE(flat.exit_code == 0);
    CHECK(flat.out == flat_xml.out);
}

TEST_CASE("osmag prepare: table answers as from the XML", "[planning][prepared][table][cli]") {
    const Prepared p;
    osmag::test::write_text(p.dir + "/points.csv", "id,x,y,level\na,2,2,1\nb,58,10,2\nd,5,10,2\n");
    const auto from_file = run_cli({"table", p.file, "--points", p.dir + "/points.csv"});
    const auto from_xml = run_cli({"table", p.map, "--points", p.dir + "/points.csv"});
    REQUIRE(from_file.exit_code == 0);
    CHECK(from_file.out == from_xml.out);
    CHECK(from_file.err == from_xml.err);
}

TEST_CASE("osmag prepare: refusals", "[planning][prepared][cli]") {
    const Prepared p;
    SECTION("another profile than prepared for") {
        const auto r = run_cli({"plan", p.file, "--from", "2,2,1", "--to", "58,10,2", "--profile", "wheeled"});
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("was prepared for profile 'pedestrian', not for 'wheeled'") != std::string::npos);
    }
    SECTION("the map changed since") {
        osmag::test::write_text(p.map, osmag::test::read_text(p.map) + "<!-- edited -->\n");
        const auto r = run_cli({"plan", p.file, "--from", "2,2,1", "--to", "58,10,2"});
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("is stale: " + p.map + " changed since it was prepared") != std::string::npos);
        CHECK(r.err.find("run osmag prepare again") != std::string::npos);
    }
    SECTION("the map is gone: a warning, then the answer") {
        std::filesystem::remove(p.map);
        const auto r = run_cli({"plan", p.file, "--from", "2,2,1", "--to", "58,10,2", "--json"});
        CHECK(r.exit_code == 0);
        CHECK(r.err == "osmag plan: warning: " + p.map + " (the map it was prepared from) is not there: not checked for changes\n");
    }
    SECTION("--origin with a prepared file") {
        const auto r = run_cli({"plan", p.file, "--from", "2,2,1", "--to", "58,10,2", "--origin", "31,121"});
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("give --origin to osmag prepare") != std::string::npos);
    }
    SECTION("a truncated file") {
        const std::string bytes = osmag::test::read_text(p.file);
        osmag::test::write_text(p.file, bytes.substr(0, bytes.size() - 100));
        const auto r = run_cli({"table", p.file, "--points", p.file});
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("osmag table: " + p.file + ": truncated") == 0);
    }
    SECTION("the output exists: kept unless -O") {
        const auto before = osmag::test::read_text(p.file);
        const auto again = run_cli({"prepare", p.map, "-o", p.file});
        CHECK(again.exit_code == 2);
        CHECK(osmag::test::read_text(p.file) == before);
        CHECK(run_cli({"prepare", p.map, "-o", p.file, "-O", "--flat"}).exit_code == 0);
        CHECK(osmag::test::read_text(p.file) != before);
    }
    SECTION("a prepared file as prepare's input") {
        const auto r = run_cli({"prepare", p.file, "-o", p.dir + "/again.osmagp"});
        CHECK(r.exit_code == 2);
        CHECK_FALSE(std::filesystem::exists(p.dir + "/again.osmagp"));
    }
    SECTION("a robot radius: the file plans as the map does") {
        osmag::test::write_text(p.dir + "/round.json", R"({"extends": "wheeled", "radius_m": 0.3})");
        const std::string round = p.dir + "/round.osmagp", profile = p.dir + "/round.json";
        REQUIRE(run_cli({"prepare", p.map, "-o", round, "--profile", profile}).exit_code == 0);
        const std::vector<std::string> route = {"--from", "2,2,1", "--to", "58,10,2", "--json"};
        auto from_map = std::vector<std::string>{"plan", p.map, "--profile", profile};
        auto from_file = std::vector<std::string>{"plan", round};
        from_map.insert(from_map.end(), route.begin(), route.end());
        from_file.insert(from_file.end(), route.begin(), route.end());
        const auto a = run_cli(from_map), b = run_cli(from_file);
        CHECK(a.exit_code == 0);
        CHECK(b.exit_code == a.exit_code);
        CHECK(b.out == a.out);
        CHECK(nlohmann::json::parse(b.out)["found"] == true);
        // The point robot's profile is not this file's.
        const auto other = run_cli({"plan", round, "--profile", "wheeled", "--from", "2,2,1", "--to", "58,10,2"});
        CHECK(other.exit_code == 2);
        CHECK(other.err.find("was prepared for profile") != std::string::npos);
    }
}

TEST_CASE("osmag: a bus error (a prepared file truncated under a command) is a fatal error, exit 2", "[cli][prepared]") {
    // The tool reads prepared files in place; the kernel's SIGBUS for a truncated mapping
    // is sent here by hand to a command that waits on a FIFO it reads as its map.
    const std::string dir = osmag::test::temp_dir();
    const std::string fifo = dir + "/map.osm", err_path = dir + "/stderr";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const pid_t pid = osmag::test::start_cli({"info", fifo}, dir + "/stdout", err_path);
    // Once the command has opened the FIFO, it runs the CLI's main (not the forked test
    // process, whose sanitizer may catch SIGBUS too) and waits to read it: the signal.
    int writer = -1;
    for (int k = 0; k < 1000 && writer < 0; ++k) {
        writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // ENXIO until a reader opens it
        if (writer < 0) ::usleep(10000);
    }
    REQUIRE(writer >= 0);
    REQUIRE(::kill(pid, SIGBUS) == 0);
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    ::close(writer);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
    std::ifstream err(err_path);
    const std::string text{std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>()};
    CHECK(text == "osmag: fatal: a mapped input file was truncated while in use (SIGBUS); do not rewrite a prepared "
                  "planner file in place while a command reads it (copy beside it, then mv)\n");
}
