// Builds io::Documents in code for model tests (no XML reader needed).
#pragma once

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "osmag/io/document.hpp"

namespace osmag::test {

using TagList = std::vector<std::pair<std::string, std::string>>;

class DocBuilder {
public:
    static constexpr double base_lat = 31.0, base_lon = 121.0;
    /// Degrees per metre, roughly, so that coordinates read as metres in tests.
    static constexpr double step = 1e-5;

    io::Document document;

    /// A node `east`/`north` steps (≈ metres) from (base_lat, base_lon).
    io::ElementId node(double east, double north, TagList tags = {}, std::vector<io::Attribute> extra = {}) {
        io::Node n;
        n.id = next_node_--;
        n.lat = base_lat + north * step;
        n.lon = base_lon + east * step;
        n.attributes = {{"id", std::to_string(n.id)}};
        for (auto& a : extra) n.attributes.push_back(std::move(a));
        for (auto& [k, v] : tags) n.tags.push_back({k, v});
        document.nodes.push_back(std::move(n));
        return document.nodes.back().id;
    }
    io::ElementId root(double east = 0, double north = 0) {
        return node(east, north, {{"name", "root"}}, {{"root", "true"}});
    }
    io::ElementId way(io::ElementId id, std::vector<io::ElementId> nodes, const TagList& tags) {
        io::Way w;
        w.id = id;
        w.attributes = {{"id", std::to_string(id)}};
        w.nodes = std::move(nodes);
        for (auto& [k, v] : tags) w.tags.push_back({k, v});
        document.ways.push_back(std::move(w));
        return id;
    }
    /// A closed rectangular area [x0, x1] × [y0, y1] with osmAG:type=area and `tags`.
    io::ElementId area(io::ElementId id, double x0, double y0, double x1, double y1, TagList tags) {
        const auto a = node(x0, y0), b = node(x1, y0), c = node(x1, y1), d = node(x0, y1);
        tags.insert(tags.begin(), {"osmAG:type", "area"});
        return way(id, {a, b, c, d, a}, tags);
    }
    /// A passage along the segment (x0, y0)–(x1, y1) with its own two nodes.
    io::ElementId passage(io::ElementId id, double x0, double y0, double x1, double y1, TagList tags) {
        const auto a = node(x0, y0), b = node(x1, y1);
        tags.insert(tags.begin(), {"osmAG:type", "passage"});
        return way(id, {a, b}, tags);
    }

private:
    io::ElementId next_node_ = -1;
};

}  // namespace osmag::test
