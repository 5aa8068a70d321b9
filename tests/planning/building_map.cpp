#include "building_map.hpp"

namespace osmag::test {

BuildingMap building_map(const BuildingOptions& options) {
    MapBuilder b;
    BuildingMap map;
    b.share(24, 1);
    b.share(24, 3);
    b.share(-4, 1);
    b.share(-4, 3);
    const auto ref = [&](const std::string& name) {
        return options.name_references ? name : std::to_string(map.ids.at(name));
    };
    using Ring = std::vector<std::pair<double, double>>;
    const auto add_area = [&](const std::string& name, const Ring& ring, int layer, MapBuilder::Tags tags,
                              const std::string& parent) {
        tags.push_back({"name", name});
        if (!parent.empty()) tags.push_back({"osmAG:parent", ref(parent)});
        map.ids[name] = b.area(ring, layer, tags);
    };
    const auto add_passage = [&](const std::string& name, std::pair<double, double> p, std::pair<double, double> q,
                                 int layer, const std::string& from, const std::string& to, MapBuilder::Tags tags) {
        tags.push_back({"name", name});
        tags.push_back({"osmAG:from", ref(from)});
        tags.push_back({"osmAG:to", ref(to)});
        map.ids[name] = b.passage(p, q, layer, layer, tags);
    };
    const Ring outline{{-4, 0}, {24, 0}, {24, 10}, {-4, 10}};
    add_area("B", outline, 0, {{"osmAG:areaType", "structure"}, {"level", "1;2"}}, "");
    for (int level = 1; level <= 2; ++level) {
        const std::string l = std::to_string(level);
        const MapBuilder::Tags on_level{{"level", l}};
        auto tags = [&](const char* type) {
            MapBuilder::Tags t = on_level;
            t.push_back({"osmAG:areaType", type});
            return t;
        };
        add_area("F" + l, outline, level, tags("structure"), "B");
        Ring corridor{{0, 0}};
        if (level == 1) corridor.insert(corridor.end(), {{2, 0}, {3, 0}, {17, 0}, {18, 0}});
        corridor.insert(corridor.end(), {{20, 0}, {20, 1}, {20, 3}, {20, 4}, {16, 4}, {15, 4}, {8, 4}, {3, 4},
                                         {2, 4}, {0, 4}, {0, 3}, {0, 1}});
        add_area("C" + l, corridor, level, tags("corridor"), "F" + l);
        add_area("R" + l + "a", {{0, 4}, {2, 4}, {3, 4}, {8, 4}, {8, 10}, {0, 10}}, level, tags("room"), "F" + l);
        if (level == 1)
            add_area("R1b", {{8, 4}, {15, 4}, {16, 4}, {20, 4}, {20, 10}, {8, 10}}, level, tags("room"), "F1");
        else  // L-shaped: a reflex vertex at (14, 6)
            add_area("R2b", {{8, 4}, {15, 4}, {16, 4}, {20, 4}, {20, 10}, {14, 10}, {14, 6}, {8, 6}}, level,
                     tags("room"), "F2");
        add_area("E" + l, {{20, 0}, {24, 0}, {24, 1}, {24, 3}, {24, 4}, {20, 4}, {20, 3}, {20, 1}}, level,
                 tags("elevator"), "F" + l);
        add_area("S" + l, {{-4, 0}, {0, 0}, {0, 1}, {0, 3}, {0, 4}, {-4, 4}, {-4, 3}, {-4, 1}}, level,
                 tags("stairs"), "F" + l);
        add_passage("door-R" + l + "a", {2, 4}, {3, 4}, level, "C" + l, "R" + l + "a", on_level);
        add_passage("door-R" + l + "b", {15, 4}, {16, 4}, level, "C" + l, "R" + l + "b", on_level);
        add_passage("door-E" + l, {20, 1}, {20, 3}, level, "C" + l, "E" + l, on_level);
        add_passage("door-S" + l, {0, 1}, {0, 3}, level, "C" + l, "S" + l, on_level);
    }
    add_passage("lift", {24, 1}, {24, 3}, 2, "E1", "E2", {{"level", "2"}});
    add_passage("flight", {-4, 1}, {-4, 3}, 2, "S1", "S2", {{"level", "2"}});
    add_area("yard", {{0, -6}, {20, -6}, {20, 0}, {18, 0}, {17, 0}, {3, 0}, {2, 0}, {0, 0}}, 1,
             {{"osmAG:areaType", "room"}, {"level", "1"}, {"surface", "grass"}}, "");
    add_passage("yard-west", {2, 0}, {3, 0}, 1, "C1", "yard", {{"level", "1"}});
    MapBuilder::Tags east{{"level", "1"}};
    if (options.kerb_on_east_yard_door) east.push_back({"kerb:height", "0.1"});
    add_passage("yard-east", {17, 0}, {18, 0}, 1, "C1", "yard", east);
    map.xml = b.xml(options.reverse_ways);
    return map;
}

}  // namespace osmag::test
