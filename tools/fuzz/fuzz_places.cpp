// libFuzzer harness: the places table of plan --queries and table --points, then a cost
// table between the places read, on a small fixed map (two rooms and a door). Only
// PlacesError may leave the reader; every place read has finite coordinates; the table
// has a cell per pair, and a cell with a route has a finite cost of at least 0.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "osmag/interop/places_csv.hpp"
#include "osmag/model/map.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"

namespace {

const char* two_rooms = R"(<osm version='0.6'>
<node id='-1' lat='31' lon='121'><tag k='name' v='root'/></node>
<node id='-2' lat='31' lon='121'/><node id='-3' lat='31' lon='121.00004'/>
<node id='-4' lat='31.00003' lon='121.00004'/><node id='-5' lat='31.00003' lon='121'/>
<node id='-6' lat='31' lon='121.00008'/><node id='-7' lat='31.00003' lon='121.00008'/>
<node id='-8' lat='31.00001' lon='121.00004'/><node id='-9' lat='31.00002' lon='121.00004'/>
<way id='-10'><nd ref='-2'/><nd ref='-3'/><nd ref='-8'/><nd ref='-9'/><nd ref='-4'/><nd ref='-5'/><nd ref='-2'/>
<tag k='osmAG:type' v='area'/><tag k='osmAG:areaType' v='room'/><tag k='name' v='A'/><tag k='level' v='1'/></way>
<way id='-11'><nd ref='-3'/><nd ref='-6'/><nd ref='-7'/><nd ref='-4'/><nd ref='-9'/><nd ref='-8'/><nd ref='-3'/>
<tag k='osmAG:type' v='area'/><tag k='osmAG:areaType' v='room'/><tag k='name' v='B'/><tag k='level' v='1'/></way>
<way id='-12'><nd ref='-8'/><nd ref='-9'/><tag k='osmAG:type' v='passage'/><tag k='osmAG:from' v='A'/>
<tag k='osmAG:to' v='B'/><tag k='level' v='1'/></way>
</osm>)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace osmag;
    static const auto map = model::Map::from_string(two_rooms, "two_rooms.osm");
    static const planning::Planner planner(map->graph,
                                           planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    interop::PlacesLimits limits;
    limits.max_rows = 64;
    for (const auto& prefixes : {std::vector<std::string>{""}, std::vector<std::string>{"start_", "goal_"}}) {
        try {
            const auto rows = interop::parse_places_csv(text, "fuzz.csv", map->graph.frame(), prefixes, limits);
            std::vector<planning::PlacePoint> places;
            for (const auto& row : rows) {
                OSMAG_FUZZ_CHECK(row.places.size() == prefixes.size());
                for (const auto& p : row.places) {
                    OSMAG_FUZZ_CHECK(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.level));
                    if (places.size() < 16) places.push_back(p);
                }
            }
            const auto table = planner.table(places, places);
            OSMAG_FUZZ_CHECK(table.cells.size() == places.size() * places.size());
            for (const auto& cell : table.cells)
                if (cell.found) OSMAG_FUZZ_CHECK(std::isfinite(cell.cost) && cell.cost >= 0);
        } catch (const interop::PlacesError&) {
        }
    }
    return 0;
}
