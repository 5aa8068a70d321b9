// The places table of plan --queries and table --points: columns by header, in any order,
// local or WGS84 per place, ids echoed; every problem named by file, line and column.
#include <catch2/catch.hpp>

#include "osmag/interop/places_csv.hpp"
#include "osmag/io/csv.hpp"

using namespace osmag;
using interop::PlacesError;

namespace {

const model::LocalFrame frame(31.0, 121.0);

std::string error_of(const std::string& text, const std::vector<std::string>& prefixes) {
    try {
        interop::parse_places_csv(text, "q.csv", frame, prefixes);
    } catch (const PlacesError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("csv lines: quotes, blanks, carriage returns", "[interop][csv]") {
    CHECK(io::split_csv_line("a, b ,\"c,d\",\"e\"\"f\"\r") == std::vector<std::string>{"a", "b", "c,d", "e\"f"});
    CHECK(io::split_csv_line("") == std::vector<std::string>{""});
    CHECK(io::split_csv_line(",") == std::vector<std::string>{"", ""});
    CHECK(io::parse_finite("1e3") == 1000.0);
    CHECK_FALSE(io::parse_finite("nan"));
    CHECK_FALSE(io::parse_finite("1 "));
    CHECK_FALSE(io::parse_finite(""));
    io::LineReader lines("one\r\ntwo\n\nthree");
    CHECK(*lines.next() == "one");
    CHECK(*lines.next() == "two");
    CHECK(lines.next()->empty());
    CHECK(*lines.next() == "three");
    CHECK(lines.number() == 4);
    CHECK_FALSE(lines.next());
}

TEST_CASE("places: local and WGS84 columns, ids, comments", "[interop][places]") {
    const std::string text =
        "# queries\n"
        "note,goal_lat,goal_lon,goal_level,id,start_x,start_y,start_level\n"
        "\n"
        "x,31,121,2,\"q, 1\",4.5,-3,1\n"
        "y,31.0001,121,1,q2,0,0,-1\n";
    const auto rows = interop::parse_places_csv(text, "q.csv", frame, {"start_", "goal_"});
    REQUIRE(rows.size() == 2);
    CHECK(rows[0].line == 4);
    CHECK(rows[0].id == "q, 1");
    CHECK(rows[0].places[0].x == 4.5);
    CHECK(rows[0].places[0].y == -3.0);
    CHECK(rows[0].places[0].level == 1.0);
    CHECK(rows[0].places[1].x == Approx(0.0).margin(1e-9));  // the frame's origin
    CHECK(rows[0].places[1].level == 2.0);
    CHECK(rows[1].places[1].y == Approx(11.09).margin(0.01));  // 0.0001° north
    CHECK(rows[1].places[0].level == -1.0);
    const auto points = interop::parse_places_csv("x,y,level\n1,2,3\n", "p.csv", frame, {""});
    REQUIRE(points.size() == 1);
    CHECK(points[0].id.empty());
    CHECK(points[0].places[0].x == 1.0);
}

TEST_CASE("places: every problem names the file, the line and the column", "[interop][places]") {
    const std::string local = "id,start_x,start_y,start_level,goal_x,goal_y,goal_level\n";
    const std::string geo = "id,start_lat,start_lon,start_level,goal_lat,goal_lon,goal_level\n";
    const std::vector<std::string> both{"start_", "goal_"};
    CHECK(error_of(local + "a,12abc,7,1,4,7,2\n", both) == "q.csv:2: column start_x: not a number: '12abc'");
    CHECK(error_of(local + "a,4,nan,1,4,7,2\n", both) == "q.csv:2: column start_y: not a number: 'nan'");
    CHECK(error_of(local + "a,4,7,1,4\n", both) == "q.csv:2: column goal_y: missing");
    CHECK(error_of(geo + "a,91,121,1,31,121,1\n", both) == "q.csv:2: column start_lat: latitude out of range: 91");
    CHECK(error_of(geo + "a,31,121,1,31,-180.5,1\n", both) == "q.csv:2: column goal_lon: longitude out of range: -180.5");
    CHECK(error_of("id,start_x,start_y,goal_x,goal_y,goal_level\n", both) == "q.csv: missing column start_level");
    CHECK(error_of("", both) == "q.csv is empty");
    CHECK(error_of("# only a comment\n", both) == "q.csv is empty");
    interop::PlacesLimits limits;
    limits.max_rows = 1;
    try {
        interop::parse_places_csv("x,y,level\n1,2,3\n4,5,6\n", "p.csv", frame, {""}, limits);
        FAIL("no error");
    } catch (const PlacesError& e) {
        CHECK(std::string(e.what()) == "p.csv:3: more than 1 rows");
    }
    CHECK_THROWS_AS(interop::read_places_csv("/nonexistent/q.csv", frame, both), PlacesError);
}
