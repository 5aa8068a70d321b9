// The pairs file of `osmag align`: a header naming the columns, then one pair a line.
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "osmag/io/csv.hpp"
#include "osmag/merge/align.hpp"

namespace osmag::merge {
namespace {

// Where the four coordinates are: b_x, b_y, a_x, a_y (or the lat/lon names), by header.
struct Columns {
    std::array<std::size_t, 4> index{};
    bool geographic = false;
    std::size_t count = 0;
};

Columns parse_header(std::string_view line, const std::string& where) {
    const auto names = io::split_csv_line(line);
    const auto find = [&](std::string_view name) -> std::optional<std::size_t> {
        for (std::size_t k = 0; k < names.size(); ++k)
            if (names[k] == name) return k;
        return std::nullopt;
    };
    Columns c;
    c.count = names.size();
    for (const bool geographic : {false, true}) {
        const std::array<const char*, 4> wanted = geographic ? std::array<const char*, 4>{"b_lat", "b_lon", "a_lat", "a_lon"}
                                                             : std::array<const char*, 4>{"b_x", "b_y", "a_x", "a_y"};
        std::size_t found = 0;
        for (std::size_t k = 0; k < 4; ++k)
            if (const auto at = find(wanted[k])) c.index[k] = *at, ++found;
        if (found == 4) {
            c.geographic = geographic;
            return c;
        }
    }
    throw AlignError(where + ": the header must name the columns b_x,b_y,a_x,a_y (metres) or b_lat,b_lon,a_lat,a_lon");
}

PointPair parse_pair(std::string_view line, const Columns& c, const std::string& where, const model::LocalFrame& b_frame,
                     const model::LocalFrame& a_frame) {
    const auto values = io::split_csv_line(line);
    if (values.size() != c.count)
        throw AlignError(where + ": " + std::to_string(values.size()) + " fields, the header has " + std::to_string(c.count));
    std::array<double, 4> v{};
    for (std::size_t k = 0; k < 4; ++k) {
        const auto parsed = io::parse_finite(values[c.index[k]]);
        if (!parsed) throw AlignError(where + ": '" + values[c.index[k]] + "' is not a finite number");
        v[k] = *parsed;
    }
    PointPair pair;
    if (c.geographic) {
        for (const std::size_t k : {0, 2})
            if (std::abs(v[k]) > 90 || std::abs(v[k + 1]) > 180)
                throw AlignError(where + ": latitude or longitude out of range");
        pair.b = b_frame.to_local(v[0], v[1]);
        pair.a = a_frame.to_local(v[2], v[3]);
    } else {
        pair.b = {v[0], v[1]};
        pair.a = {v[2], v[3]};
    }
    return pair;
}

}  // namespace

std::vector<PointPair> parse_pairs_csv(std::string_view text, const std::string& name, const model::LocalFrame& b_frame,
                                       const model::LocalFrame& a_frame, const PairsLimits& limits) {
    if (text.size() > limits.max_bytes)
        throw AlignError(name + ": " + std::to_string(text.size()) + " bytes; the limit is " + std::to_string(limits.max_bytes));
    std::optional<Columns> columns;
    std::vector<PointPair> pairs;
    io::LineReader lines(text);
    while (const auto next = lines.next()) {
        const auto first = next->find_first_not_of(" \t");
        if (first == std::string_view::npos || (*next)[first] == '#') continue;
        const std::string_view line = *next;
        const int line_number = lines.number();
        const std::string where = name + ":" + std::to_string(line_number);
        if (!columns) {
            columns = parse_header(line, where);
            continue;
        }
        if (pairs.size() == limits.max_pairs)
            throw AlignError(where + ": more than " + std::to_string(limits.max_pairs) + " pairs");
        pairs.push_back(parse_pair(line, *columns, where, b_frame, a_frame));
        pairs.back().line = line_number;
    }
    if (!columns) throw AlignError(name + ": no header line (b_x,b_y,a_x,a_y or b_lat,b_lon,a_lat,a_lon)");
    return pairs;
}

std::vector<PointPair> read_pairs_csv(const std::string& path, const model::LocalFrame& b_frame,
                                      const model::LocalFrame& a_frame, const PairsLimits& limits) {
    std::optional<std::string> text;
    try {
        text = io::read_table_file(path, limits.max_bytes);
    } catch (const std::length_error& e) {
        throw AlignError(path + ": " + e.what() + "; the limit of a pairs file");
    }
    if (!text) throw AlignError(path + ": cannot open the pairs file");
    return parse_pairs_csv(*text, path, b_frame, a_frame, limits);
}

}  // namespace osmag::merge
