// Tables of places (plan --queries, table --points): the header, then a row per query.
#include "osmag/interop/places_csv.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "osmag/io/csv.hpp"

namespace osmag::interop {
namespace {

// Where one place's three numbers are, and whether they are lat/lon.
struct PlaceColumns {
    std::array<std::size_t, 3> index{};
    std::array<std::string, 3> names;
    bool geographic = false;
};

struct Header {
    std::vector<PlaceColumns> places;
    std::optional<std::size_t> id;
};

Header parse_header(std::string_view line, const std::string& name, const std::vector<std::string>& prefixes) {
    const auto names = io::split_csv_line(line);
    const auto find = [&](const std::string& wanted) -> std::optional<std::size_t> {
        for (std::size_t k = 0; k < names.size(); ++k)
            if (names[k] == wanted) return k;
        return std::nullopt;
    };
    Header header;
    header.id = find("id");
    for (const auto& prefix : prefixes) {
        PlaceColumns c;
        c.geographic = !find(prefix + "x") && find(prefix + "lat");
        c.names = c.geographic ? std::array<std::string, 3>{prefix + "lat", prefix + "lon", prefix + "level"}
                               : std::array<std::string, 3>{prefix + "x", prefix + "y", prefix + "level"};
        for (std::size_t k = 0; k < 3; ++k) {
            const auto at = find(c.names[k]);
            if (!at) throw PlacesError(name + ": missing column " + c.names[k]);
            c.index[k] = *at;
        }
        header.places.push_back(c);
    }
    return header;
}

planning::PlacePoint parse_place(const std::vector<std::string>& fields, const PlaceColumns& c, const std::string& where,
                                 const model::LocalFrame& frame) {
    std::array<double, 3> v{};
    for (std::size_t k = 0; k < 3; ++k) {
        const std::string at = where + ": column " + c.names[k] + ": ";
        if (c.index[k] >= fields.size()) throw PlacesError(at + "missing");
        const auto number = io::parse_finite(fields[c.index[k]]);
        if (!number) throw PlacesError(at + "not a number: '" + fields[c.index[k]] + "'");
        v[k] = *number;
        if (c.geographic && k == 0 && std::abs(v[0]) > 90) throw PlacesError(at + "latitude out of range: " + fields[c.index[k]]);
        if (c.geographic && k == 1 && std::abs(v[1]) > 180)
            throw PlacesError(at + "longitude out of range: " + fields[c.index[k]]);
    }
    if (!c.geographic) return {v[0], v[1], v[2]};
    const auto local = frame.to_local(v[0], v[1]);
    return {local.x, local.y, v[2]};
}

}  // namespace

std::vector<PlaceRow> parse_places_csv(std::string_view text, const std::string& name, const model::LocalFrame& frame,
                                       const std::vector<std::string>& prefixes, const PlacesLimits& limits) {
    if (text.size() > limits.max_bytes)
        throw PlacesError(name + ": " + std::to_string(text.size()) + " bytes; the limit is " +
                          std::to_string(limits.max_bytes));
    io::LineReader lines(text);
    std::optional<Header> header;
    std::vector<PlaceRow> rows;
    while (const auto line = lines.next()) {
        if (line->find_first_not_of(" \t") == std::string_view::npos || line->front() == '#') continue;
        if (!header) {
            header = parse_header(*line, name, prefixes);
            continue;
        }
        const std::string where = name + ":" + std::to_string(lines.number());
        if (rows.size() == limits.max_rows) throw PlacesError(where + ": more than " + std::to_string(limits.max_rows) + " rows");
        const auto fields = io::split_csv_line(*line);
        PlaceRow row;
        row.line = lines.number();
        if (header->id && *header->id < fields.size()) row.id = fields[*header->id];
        for (const auto& c : header->places) row.places.push_back(parse_place(fields, c, where, frame));
        rows.push_back(std::move(row));
    }
    if (!header) throw PlacesError(name + " is empty");
    return rows;
}

std::vector<PlaceRow> read_places_csv(const std::string& path, const model::LocalFrame& frame,
                                      const std::vector<std::string>& prefixes, const PlacesLimits& limits) {
    std::optional<std::string> text;
    try {
        text = io::read_table_file(path, limits.max_bytes);
    } catch (const std::length_error& e) {
        throw PlacesError(path + ": " + e.what() + "; the limit of a places file");
    }
    if (!text) throw PlacesError("cannot read " + path);
    return parse_places_csv(*text, path, frame, prefixes, limits);
}

}  // namespace osmag::interop
