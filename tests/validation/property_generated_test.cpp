// Properties of validation on generated maps, for random seeds: each seed picks a map from
// osmag-generate (grid with random buildings / floors / rooms, or the campus); the map
// validates clean, and each kind of defect, injected into a random area or passage of it,
// is reported with its code and names the element it was injected into.
#include <catch2/catch.hpp>

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "generator/map_generator.hpp"
#include "helpers.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"
#include "support/support.hpp"

using namespace osmag;

namespace {

/// A fresh file with the map of `layout` (osmag-generate's maps, library osmag_mapgen).
std::string generate(const mapgen::Layout& layout) {
    const std::string path = test::temp_dir() + "/generated.osm";
    io::write_file(mapgen::generate_map(layout).document, path);
    return path;
}

/// The seed's map: the campus one time in four, else a grid of 1-3 buildings, floors and
/// rooms; `arguments` gets osmag-generate's arguments for the same map.
mapgen::Layout layout_for_seed(unsigned seed, std::string& arguments) {
    std::mt19937 random(seed);
    if (random() % 4 == 0) {
        arguments = "campus";
        return {};
    }
    // Rooms are drawn first: the order in which GCC evaluated the one expression that built
    // the arguments before, so every seed keeps its map.
    const int rooms = 1 + static_cast<int>(random() % 3);
    const int floors = 1 + static_cast<int>(random() % 3);
    const int buildings = 1 + static_cast<int>(random() % 3);
    arguments = "grid --buildings " + std::to_string(buildings) + " --floors " + std::to_string(floors) +
                " --rooms " + std::to_string(rooms);
    return {buildings, floors, rooms};
}

Diagnostics validate_document(const io::Document& document) {
    // Through the text, so that the reader's own diagnostics (duplicate ids, short ways)
    // are part of it as for a file.
    const auto read = io::read_string(io::write_string(document), "defect.osm");
    Diagnostics load = read.diagnostics;
    const auto graph = model::AreaGraph::build(read.document, load);
    return validation::validate(graph, load);
}

std::vector<std::size_t> ways_of_type(const io::Document& doc, const std::string& type, const char* area_type = nullptr) {
    std::vector<std::size_t> found;
    for (std::size_t i = 0; i < doc.ways.size(); ++i) {
        const auto t = doc.ways[i].tag("osmAG:type");
        if (!t || *t != type) continue;
        if (area_type) {
            const auto a = doc.ways[i].tag("osmAG:areaType");
            if (!a || *a != area_type) continue;
        }
        found.push_back(i);
    }
    return found;
}

/// A new node `east` and `north` metres from node `of`.
io::ElementId add_node_near(io::Document& doc, io::ElementId of, double east, double north) {
    const io::Node* base = doc.find_node(of);
    REQUIRE(base);
    io::Node node;
    node.id = doc.fresh_id();
    node.lat = base->lat + north / 111320.0;
    node.lon = base->lon + east / 95000.0;
    const io::ElementId id = node.id;
    doc.add_node(node);
    return id;
}

struct Defect {
    const char* code;
    const char* kind;  // "room", "passage": where it is injected
    /// Changes way `w` of `doc` (and returns nothing); may add nodes or ways.
    std::function<void(io::Document& doc, io::Way& w, std::mt19937& random)> inject;
};

const std::vector<Defect>& defects() {
    static const std::vector<Defect> all{
        {"hierarchy.self_parent", "room",
         [](io::Document&, io::Way& w, std::mt19937&) { w.set_tag("osmAG:parent", std::to_string(w.id)); }},
        {"reference.dangling", "room",
         [](io::Document&, io::Way& w, std::mt19937&) { w.set_tag("osmAG:parent", "no-such-area"); }},
        {"level.unparseable", "room", [](io::Document&, io::Way& w, std::mt19937&) { w.set_tag("level", "abc"); }},
        {"area.missing_level", "room", [](io::Document&, io::Way& w, std::mt19937&) { w.remove_tag("level"); }},
        {"area.missing_type", "room", [](io::Document&, io::Way& w, std::mt19937&) { w.remove_tag("osmAG:areaType"); }},
        {"area.unknown_type", "room",
         [](io::Document&, io::Way& w, std::mt19937&) { w.set_tag("osmAG:areaType", "spaceship"); }},
        {"area.not_closed", "room", [](io::Document&, io::Way& w, std::mt19937&) { w.nodes.pop_back(); }},
        {"area.repeated_vertex", "room",
         [](io::Document&, io::Way& w, std::mt19937& random) {
             const std::size_t at = 1 + random() % (w.nodes.size() - 2);
             w.nodes.insert(w.nodes.begin() + static_cast<long>(at), w.nodes[at]);
         }},
        {"area.self_intersection", "room",
         [](io::Document& doc, io::Way& w, std::mt19937&) {
             // A bow tie on the room's first node a: a → c → b → d → a with c north-east,
             // b east, d north of a; the diagonals a-c and b-d cross.
             const io::ElementId a = w.nodes[0];
             const io::ElementId c = add_node_near(doc, a, 3, 3), b = add_node_near(doc, a, 3, 0),
                                 d = add_node_near(doc, a, 0, 3);
             w.nodes = {a, c, b, d, a};
         }},
        {"hierarchy.child_outside_parent", "room",
         [](io::Document& doc, io::Way& w, std::mt19937& random) {
             const std::size_t at = 1 + random() % (w.nodes.size() - 2);
             w.nodes[at] = add_node_near(doc, w.nodes[at], 200, 200);
         }},
        {"hierarchy.level_mismatch", "room", [](io::Document&, io::Way& w, std::mt19937&) { w.set_tag("level", "77"); }},
        {"osm.missing_node", "room",
         [](io::Document&, io::Way& w, std::mt19937&) { w.nodes.insert(w.nodes.begin() + 1, -987654321); }},
        {"passage.same_area", "passage",
         [](io::Document&, io::Way& w, std::mt19937&) { w.set_tag("osmAG:to", *w.tag("osmAG:from")); }},
        {"passage.missing_end", "passage", [](io::Document&, io::Way& w, std::mt19937&) { w.remove_tag("osmAG:to"); }},
        {"reference.dangling", "passage",
         [](io::Document&, io::Way& w, std::mt19937&) { w.set_tag("osmAG:from", "nowhere"); }},
        {"passage.too_few_nodes", "passage", [](io::Document&, io::Way& w, std::mt19937&) { w.nodes.resize(1); }},
        {"passage.many_nodes", "passage",
         [](io::Document& doc, io::Way& w, std::mt19937&) {
             // A third node halfway between the two.
             const io::Node* a = doc.find_node(w.nodes.front());
             const io::Node* b = doc.find_node(w.nodes.back());
             REQUIRE((a && b));
             io::Node middle;
             middle.id = doc.fresh_id();
             middle.lat = (a->lat + b->lat) / 2;
             middle.lon = (a->lon + b->lon) / 2;
             w.nodes.insert(w.nodes.begin() + 1, middle.id);
             doc.add_node(middle);
         }},
        {"passage.node_off_boundary", "passage",
         [](io::Document& doc, io::Way& w, std::mt19937&) { w.nodes[1] = add_node_near(doc, w.nodes[1], 1, 1); }},
        {"level.passage_mismatch", "passage", [](io::Document&, io::Way& w, std::mt19937&) { w.set_tag("level", "77"); }},
    };
    return all;
}

}  // namespace

TEST_CASE("property: generated maps validate clean and every injected defect is reported", "[validation][property]") {
    std::size_t injected = 0;
    for (unsigned seed = 1; seed <= 4; ++seed) {
        std::string arguments;
        const auto layout = layout_for_seed(seed, arguments);
        INFO("seed " << seed << ": osmag-generate " << arguments);
        const auto clean = test::validate_file(generate(layout));
        CHECK(clean->load.empty());
        CHECK(clean->diagnostics.empty());
        std::mt19937 random(seed * 7919u);
        const auto rooms = ways_of_type(clean->document, "area", "room");
        const auto passages = ways_of_type(clean->document, "passage");
        REQUIRE(!rooms.empty());
        REQUIRE(!passages.empty());
        for (const auto& defect : defects()) {
            const bool on_room = std::string(defect.kind) == "room";
            const auto& candidates = on_room ? rooms : passages;
            io::Document doc = clean->document;
            io::Way& way = doc.ways[candidates[random() % candidates.size()]];
            INFO(defect.code << " injected into way/" << way.id);
            defect.inject(doc, way, random);
            const std::string victim = "way/" + std::to_string(way.id);
            const auto diagnostics = validate_document(doc);
            std::size_t naming_victim = 0;
            for (const auto* d : test::with_code(diagnostics, defect.code))
                for (const auto& element : d->elements) naming_victim += element == victim;
            CHECK(naming_victim >= 1);
            ++injected;
        }
    }
    CHECK(injected == 4 * defects().size());
}
