// OSM `level` values: "1", "-1", "0.5", lists "1;2" and ranges "1-3" (and "-2--1").
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace osmag::model {

/// A set of levels, sorted ascending, without duplicates.
class LevelSet {
public:
    LevelSet() = default;
    /// Sorts and removes duplicates. Precondition: every value is finite.
    explicit LevelSet(std::vector<double> levels);

    /// Largest number of levels one range item may expand to ("1-1000" is the limit);
    /// longer ranges are rejected rather than allocated.
    static constexpr std::size_t max_range_levels = 1000;

    /// Parses an OSM level value: items separated by ';', each a number or a range
    /// "A-B" of two numbers. Ranges include every integer between their ends and the ends
    /// themselves ("1-3" → 1,2,3; "0.5-2" → 0.5,1,2). Whitespace around items and range
    /// ends is allowed. Returns nullopt for text that is not a level: "abc", "", "1;;2",
    /// "1;", descending ranges "3-1", "nan", "inf", exponents "1e3", ranges longer than
    /// max_range_levels. -0 reads as 0. O(length + levels · log levels).
    static std::optional<LevelSet> parse(std::string_view text);

    const std::vector<double>& values() const noexcept { return levels_; }
    bool empty() const noexcept { return levels_.empty(); }
    std::size_t size() const noexcept { return levels_.size(); }
    /// O(log size).
    bool contains(double level) const noexcept;
    /// True when the two sets share a level. O(size + other.size).
    bool intersects(const LevelSet& other) const noexcept;
    double lowest() const { return levels_.front(); }   ///< precondition: !empty()
    double highest() const { return levels_.back(); }   ///< precondition: !empty()
    /// Canonical text: "1", "1;2", "0.5" (ranges are written out as lists).
    std::string str() const;

    friend bool operator==(const LevelSet& a, const LevelSet& b) noexcept { return a.levels_ == b.levels_; }
    friend bool operator!=(const LevelSet& a, const LevelSet& b) noexcept { return !(a == b); }

private:
    std::vector<double> levels_;
};

/// Canonical text of one level: 1 → "1", 0.5 → "0.5", -1 → "-1" (shortest text that
/// reads back to the same double, never in exponent form).
std::string level_to_string(double level);

/// Parses a plain decimal number as OSM writes them: optional '-' or '+', digits with an
/// optional fraction ("3", "-1", "0.5", ".5", "2."). No exponent, no "nan"/"inf", no
/// surrounding space. Used for `level` items and `height`.
std::optional<double> parse_decimal(std::string_view text) noexcept;

/// Parses an OSM `height` value in metres: a decimal number > 0, optionally followed by
/// " m" or "m" ("3.2", "3.2 m"). Surrounding whitespace is allowed.
std::optional<double> parse_height(std::string_view text) noexcept;

}  // namespace osmag::model
