#include "start_tag_scanner.hpp"

#include <cstdint>
#include <cstring>

namespace osmag::io {

namespace {

/// Whether text[0, size) holds '"' or '>', eight bytes at a time.
bool has_quote_or_greater(const char* text, std::size_t size) noexcept {
    constexpr std::uint64_t ones = 0x0101010101010101ull, highs = 0x8080808080808080ull;
    const auto has_byte = [](std::uint64_t word, std::uint64_t pattern) {
        const std::uint64_t x = word ^ pattern;
        return ((x - ones) & ~x & highs) != 0;
    };
    const auto word_has = [&](std::size_t at) {
        std::uint64_t word;
        std::memcpy(&word, text + at, 8);
        return has_byte(word, ones * '"') || has_byte(word, ones * '>');
    };
    if (size < 8) {
        for (std::size_t i = 0; i < size; ++i) {
            if (text[i] == '"' || text[i] == '>') return true;
        }
        return false;
    }
    for (std::size_t i = 0; i + 8 < size; i += 8) {
        if (word_has(i)) return true;
    }
    return word_has(size - 8);  // the last eight bytes, overlapping the loop's
}

}  // namespace

void StartTagScanner::locate(const xmlParserInput* input) noexcept {
    // The last tag's text may lie in a buffer libxml2 has since reallocated.
    found_ = false;
    text_ = {};
    if (!input || !input->cur || !input->base || input->cur >= input->end) return;
    const xmlChar* end = input->cur;
    if (*end != '>' && *end != '/') return;
    const void* begin_found = ::memrchr(input->base, '<', static_cast<std::size_t>(end - input->base));
    if (!begin_found) return;
    const auto* begin = static_cast<const xmlChar*>(begin_found);
    text_ = std::string_view(sax::chars(begin), static_cast<std::size_t>(end - begin));
    empty_form_ = *end == '/';
    found_ = true;
}

bool StartTagScanner::plain(const xmlChar* localname, const sax::Attributes& attributes) const noexcept {
    if (!found_) return false;
    const char* p = text_.data();
    const char* const end = p + text_.size();
    const std::size_t name_length = std::strlen(sax::chars(localname));
    if (static_cast<std::size_t>(end - p) < 1 + name_length || std::memcmp(p + 1, localname, name_length) != 0)
        return false;
    p += 1 + name_length;
    for (const sax::Attribute attribute : attributes) {
        if (attribute.prefix()) return false;
        // libxml2 read the name from this tag, so a value that starts right where
        // " name='" would end means exactly that text precedes it (one space, no
        // spaces around '=', single quotes).
        const char* value = p + std::strlen(sax::chars(attribute.localname())) + 3;
        if (sax::chars(attribute.value_begin()) != value || *p != ' ' || value[-1] != '\'' || value[-2] != '=')
            return false;
        p = value;
        const std::size_t v = attribute.raw_value().size();
        if (static_cast<std::size_t>(end - p) < v + 1 || p[v] != '\'') return false;
        if (has_quote_or_greater(p, v)) return false;  // the writer escapes those
        p += v + 1;
    }
    return empty_form_ ? end - p == 1 && *p == ' ' : p == end;
}

}  // namespace osmag::io
