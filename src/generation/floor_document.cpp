// A segmentation written as one osmAG floor: nodes shared by every area and passage that
// meet at a pixel corner, a structure area around the grid, rooms and corridors as its
// children, a passage at every cut.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include "corner_geometry.hpp"
#include "osmag/generation/generate.hpp"

namespace osmag::generation {
namespace {

std::string numbered(const std::string& prefix, std::size_t n, std::size_t count) {
    const int digits = std::max(2, int(std::to_string(count).size()));
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%0*zu", digits, n);
    return prefix + buffer;
}

class FloorWriter {
public:
    FloorWriter(const OccupancyGrid& grid, const GenerateOptions& options)
        : grid_(grid), options_(options), frame_(origin().lat, origin().lon),
          prefix_(options.name_prefix.empty() ? "F" + options.level : options.name_prefix) {
        doc_.osm_attributes = {{"version", "0.6"}, {"generator", "osmag generate"}};
        io::Node root;
        root.id = next_node_--;
        root.lat = origin().lat;
        root.lon = origin().lon;
        root.tags = {{"name", "root"}};
        doc_.add_node(std::move(root));
    }

    io::Document write(const Segmentation& seg) {
        std::vector<std::string> ids = area_ids(seg);
        const int w = grid_.width(), h = grid_.height();
        const int s = subpixel;
        area({{-s, -s}, {(w + 1) * s, -s}, {(w + 1) * s, (h + 1) * s}, {-s, (h + 1) * s}},
             {{"osmAG:type", "area"}, {"osmAG:areaType", "structure"}, {"osmAG:id", prefix_}, {"name", prefix_},
              {"level", options_.level}, {"height", height_text()}});
        for (std::size_t f = 0; f < seg.faces.size(); ++f) {
            const char* type = seg.faces[f].kind == FaceKind::room ? "room" : "corridor";
            area(seg.faces[f].ring, {{"osmAG:type", "area"}, {"osmAG:areaType", type}, {"osmAG:id", ids[f]},
                                     {"name", ids[f]}, {"level", options_.level}, {"osmAG:parent", prefix_},
                                     {"indoor", type}});
        }
        passages(seg, ids);
        return std::move(doc_);
    }

private:
    model::GeoPoint origin() const { return options_.origin.value_or(model::GeoPoint{0.0, 0.0}); }

    // The shortest text that reads back as the height exactly.
    std::string height_text() const {
        char buffer[64];
        const auto end = std::to_chars(buffer, buffer + sizeof buffer, options_.height).ptr;
        return std::string(buffer, end);
    }

    std::vector<std::string> area_ids(const Segmentation& seg) const {
        std::size_t room_count = 0, corridor_count = 0;
        for (const auto& face : seg.faces) ++(face.kind == FaceKind::room ? room_count : corridor_count);
        std::vector<std::string> ids;
        std::size_t rooms = 0, corridors = 0;
        for (const auto& face : seg.faces)
            ids.push_back(face.kind == FaceKind::room ? numbered(prefix_ + "-R", ++rooms, room_count)
                                                      : numbered(prefix_ + "-COR-", ++corridors, corridor_count));
        return ids;
    }

    void passages(const Segmentation& seg, const std::vector<std::string>& ids) {
        std::size_t door_count = 0, opening_count = 0;
        for (const auto& cut : seg.cuts) ++(cut.kind == CutKind::doorway ? door_count : opening_count);
        std::size_t doors = 0, openings = 0;
        for (const auto& cut : seg.cuts) {
            const bool door = cut.kind == CutKind::doorway;
            const std::string id = door ? numbered(prefix_ + "-D", ++doors, door_count)
                                        : numbered(prefix_ + "-O", ++openings, opening_count);
            const auto& [from, to] = std::minmax(cut.face_left, cut.face_right);
            io::Way way;
            way.id = next_way_--;
            way.nodes = {node(cut.a), node(cut.b)};
            way.tags = {{"osmAG:type", "passage"}, {"osmAG:id", id},       {"name", id},
                        {"osmAG:from", ids[from]}, {"osmAG:to", ids[to]}, {"level", options_.level}};
            doc_.add_way(std::move(way));
        }
    }

    void area(const CornerRing& ring, std::vector<io::Tag> tags) {
        io::Way way;
        way.id = next_way_--;
        for (const GridCorner c : ring) way.nodes.push_back(node(c));
        way.nodes.push_back(way.nodes.front());
        for (const io::Tag& tag : tags) way.tags.push_back(tag);
        doc_.add_way(std::move(way));
    }

    io::ElementId node(GridCorner c) {
        if (const auto found = nodes_.find(detail::corner_key(c)); found != nodes_.end()) return found->second;
        const model::GeoPoint geo = frame_.to_geo(local_subpixel_corner(grid_, c, options_.yaw_deg));
        io::Node n;
        n.id = next_node_--;
        n.lat = geo.lat;
        n.lon = geo.lon;
        doc_.add_node(std::move(n));
        nodes_.emplace(detail::corner_key(c), doc_.nodes.back().id);
        return doc_.nodes.back().id;
    }

    const OccupancyGrid& grid_;
    const GenerateOptions& options_;
    model::LocalFrame frame_;
    std::string prefix_;
    io::Document doc_;
    io::ElementId next_node_ = -1, next_way_ = -1;
    std::unordered_map<std::uint64_t, io::ElementId> nodes_;
};

}  // namespace

io::Document floor_document(const OccupancyGrid& grid, const Segmentation& segmentation,
                            const GenerateOptions& options) {
    return FloorWriter(grid, options).write(segmentation);
}

}  // namespace osmag::generation
