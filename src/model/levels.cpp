#include "osmag/model/levels.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace osmag::model {

namespace {

std::string_view trim(std::string_view text) noexcept {
    const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
    while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
    return text;
}

bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

/// Appends the levels of one ';'-separated item; false when it is not a level.
bool parse_item(std::string_view item, std::vector<double>& out) {
    item = trim(item);
    if (item.empty()) return false;
    if (auto single = parse_decimal(item)) {
        out.push_back(*single);
        return true;
    }
    // A range "A-B": the separating '-' follows a digit or '.', so "-2--1" splits after "-2".
    for (std::size_t dash = 1; dash < item.size(); ++dash) {
        if (item[dash] != '-') continue;
        const std::string_view low_text = trim(item.substr(0, dash));
        if (low_text.empty() || !(is_digit(low_text.back()) || low_text.back() == '.')) continue;
        const auto low = parse_decimal(low_text);
        const auto high = parse_decimal(trim(item.substr(dash + 1)));
        if (!low || !high || *low > *high) return false;
        const double first_integer = std::ceil(*low), last_integer = std::floor(*high);
        if (last_integer - first_integer + 1 > static_cast<double>(LevelSet::max_range_levels)) return false;
        out.push_back(*low);
        for (double k = first_integer; k <= last_integer; k += 1) out.push_back(k);
        out.push_back(*high);
        return true;
    }
    return false;
}

}  // namespace

std::optional<double> parse_decimal(std::string_view text) noexcept {
    std::size_t i = 0;
    bool negative = false;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) negative = text[i++] == '-';
    const std::size_t integer_begin = i;
    while (i < text.size() && is_digit(text[i])) ++i;
    std::size_t digits = i - integer_begin;
    if (i < text.size() && text[i] == '.') {
        ++i;
        const std::size_t fraction_begin = i;
        while (i < text.size() && is_digit(text[i])) ++i;
        digits += i - fraction_begin;
    }
    if (digits == 0 || i != text.size()) return std::nullopt;
    double value = 0;
    const char* begin = text.data() + integer_begin;
    const auto [end, error] = std::from_chars(begin, text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
        // from_chars rejects a leading '.' ("'.5"): read it with a leading zero.
        if (text[integer_begin] != '.') return std::nullopt;
        std::string with_zero = "0" + std::string(text.substr(integer_begin));
        const auto [end2, error2] = std::from_chars(with_zero.data(), with_zero.data() + with_zero.size(), value);
        if (error2 != std::errc() || end2 != with_zero.data() + with_zero.size()) return std::nullopt;
    }
    if (negative) value = -value;
    if (value == 0) value = 0;  // -0 → 0, so that "-0" and "0" are the same level
    return value;
}

std::optional<double> parse_height(std::string_view text) noexcept {
    text = trim(text);
    if (!text.empty() && text.back() == 'm') {
        text.remove_suffix(1);
        text = trim(text);
    }
    const auto value = parse_decimal(text);
    if (!value || !(*value > 0)) return std::nullopt;
    return value;
}

LevelSet::LevelSet(std::vector<double> levels) : levels_(std::move(levels)) {
    for (double& level : levels_) {
        if (level == 0) level = 0;
    }
    std::sort(levels_.begin(), levels_.end());
    levels_.erase(std::unique(levels_.begin(), levels_.end()), levels_.end());
}

std::optional<LevelSet> LevelSet::parse(std::string_view text) {
    std::vector<double> levels;
    std::size_t begin = 0;
    while (true) {
        const std::size_t end = text.find(';', begin);
        const std::string_view item =
            text.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
        if (!parse_item(item, levels)) return std::nullopt;
        if (end == std::string_view::npos) break;
        begin = end + 1;
    }
    return LevelSet(std::move(levels));
}

bool LevelSet::contains(double level) const noexcept {
    return std::binary_search(levels_.begin(), levels_.end(), level);
}

bool LevelSet::intersects(const LevelSet& other) const noexcept {
    auto a = levels_.begin(), b = other.levels_.begin();
    while (a != levels_.end() && b != other.levels_.end()) {
        if (*a < *b) {
            ++a;
        } else if (*b < *a) {
            ++b;
        } else {
            return true;
        }
    }
    return false;
}

std::string LevelSet::str() const {
    std::string text;
    for (std::size_t i = 0; i < levels_.size(); ++i) {
        if (i) text += ';';
        text += level_to_string(levels_[i]);
    }
    return text;
}

std::string level_to_string(double level) {
    if (level == 0) level = 0;
    char buffer[400];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, level, std::chars_format::fixed);
    if (error != std::errc()) return std::to_string(level);
    return std::string(buffer, end);
}

}  // namespace osmag::model
