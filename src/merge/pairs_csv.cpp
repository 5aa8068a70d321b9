// The pairs file of `osmag align`: a header naming the columns, then one pair a line.
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "osmag/merge/align.hpp"

namespace osmag::merge {
namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> fields(std::string_view line) {
    std::vector<std::string_view> out;
    for (;;) {
        const auto comma = line.find(',');
        out.push_back(trim(line.substr(0, comma)));
        if (comma == std::string_view::npos) return out;
        line.remove_prefix(comma + 1);
    }
}

std::optional<double> number(std::string_view text) {
    double value = 0;
    const auto* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

// Where the four coordinates are: b_x, b_y, a_x, a_y (or the lat/lon names), by header.
struct Columns {
    std::array<std::size_t, 4> index{};
    bool geographic = false;
    std::size_t count = 0;
};

Columns parse_header(std::string_view line, const std::string& where) {
    const auto names = fields(line);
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
    const auto values = fields(line);
    if (values.size() != c.count)
        throw AlignError(where + ": " + std::to_string(values.size()) + " fields, the header has " + std::to_string(c.count));
    std::array<double, 4> v{};
    for (std::size_t k = 0; k < 4; ++k) {
        const auto parsed = number(values[c.index[k]]);
        if (!parsed) throw AlignError(where + ": '" + std::string(values[c.index[k]]) + "' is not a finite number");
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
    int line_number = 0;
    while (!text.empty()) {
        const auto end = text.find('\n');
        const std::string_view line = trim(text.substr(0, end));
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
        ++line_number;
        if (line.empty() || line.front() == '#') continue;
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
    std::ifstream in(path, std::ios::binary);
    if (!in) throw AlignError(path + ": cannot open the pairs file");
    std::string text;
    char buffer[65536];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        text.append(buffer, std::size_t(in.gcount()));
        if (text.size() > limits.max_bytes)
            throw AlignError(path + ": over " + std::to_string(limits.max_bytes) + " bytes; the limit of a pairs file");
    }
    return parse_pairs_csv(text, path, b_frame, a_frame, limits);
}

}  // namespace osmag::merge
