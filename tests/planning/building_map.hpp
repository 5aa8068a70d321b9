// A small two-floor building built in code (metres in the local frame):
//
//   y=10 +--------+-----------+----+        level 1: rooms R1a, R1b, corridor C1,
//        | Ra     | Rb        | E  |        elevator E1 (east), stairs S1 (west);
//   y=4  +-dd-----+------dd---+    |        level 2 the same (R2b is L-shaped), with
//   S    |        corridor C  dd E |        inter-floor passages in the back walls of
//   y=0  +--dd--------------dd-----+        the stairs (x=-4) and the elevator (x=24);
//        |        yard (grass)     |        a grass yard south of C1 with two doors.
//   y=-6 +-------------------------+
#pragma once

#include <map>
#include <string>

#include "planning_support.hpp"

namespace osmag::test {

struct BuildingOptions {
    bool kerb_on_east_yard_door = false;  ///< kerb:height=0.1 on the yard's east door
    bool reverse_ways = false;            ///< write the ways in reverse order
    bool name_references = false;         ///< osmAG:parent/from/to by name instead of way id
};

struct BuildingMap {
    std::string xml;
    std::map<std::string, long long> ids;  ///< way ids by name ("R1a", "door-S1", …)
};

BuildingMap building_map(const BuildingOptions& options = {});

}  // namespace osmag::test
