// The small CSV dialect of osmag's input tables (pairs, places, queries): comma-separated
// fields, double quotes around a field that holds commas ("" inside is one quote), blanks
// around a field and a trailing carriage return ignored.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace osmag::io {

/// The fields of one line. O(length).
std::vector<std::string> split_csv_line(std::string_view line);

/// The whole text as a finite number (std::from_chars: no leading '+', no blanks), or nullopt.
std::optional<double> parse_finite(std::string_view text);

/// A table file's whole text, read in 64 KiB blocks; nullopt when it cannot be opened.
/// Throws std::length_error as soon as it is over `max_bytes` (nothing more is read).
std::optional<std::string> read_table_file(const std::string& path, std::size_t max_bytes);

/// The lines of `text` one by one, with their numbers (from 1), '\n' or "\r\n" ended.
class LineReader {
public:
    explicit LineReader(std::string_view text) : rest_(text) {}
    /// The next line without its end, or nullopt at the end of the text.
    std::optional<std::string_view> next();
    int number() const noexcept { return number_; }

private:
    std::string_view rest_;
    int number_ = 0;
};

}  // namespace osmag::io
