#include "osmag/io/xml_text.hpp"

#include <cstdint>

namespace osmag::io {

namespace {

/// Length of the valid UTF-8 sequence of an XML 1.0 character starting at text[i] (a byte
/// >= 0x80), or 0 when it is invalid or not an XML character.
std::size_t utf8_sequence(std::string_view text, std::size_t i) noexcept {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    std::size_t length;
    std::uint32_t code;
    if (lead >= 0xc2 && lead <= 0xdf) {
        length = 2;
        code = lead & 0x1fu;
    } else if (lead >= 0xe0 && lead <= 0xef) {
        length = 3;
        code = lead & 0x0fu;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
        length = 4;
        code = lead & 0x07u;
    } else {
        return 0;
    }
    if (i + length > text.size()) return 0;
    for (std::size_t k = 1; k < length; ++k) {
        const unsigned char c = byte(i + k);
        if ((c & 0xc0u) != 0x80u) return 0;
        code = (code << 6) | (c & 0x3fu);
    }
    const bool overlong = (length == 3 && code < 0x800) || (length == 4 && code < 0x10000);
    const bool surrogate = code >= 0xd800 && code <= 0xdfff;
    if (overlong || surrogate || code > 0x10ffff || code == 0xfffe || code == 0xffff) return 0;
    return length;
}

template <bool attribute>
bool append_escaped(std::string& out, std::string_view text) {
    std::size_t plain = 0;  // start of the run of bytes copied unchanged
    const auto flush = [&](std::size_t end) { out.append(text.data() + plain, end - plain); };
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        const char* replacement = nullptr;
        switch (c) {
            case '&': replacement = "&amp;"; break;
            case '<': replacement = "&lt;"; break;
            case '>':  // in text only "]]>" needs it
                replacement = attribute || (i >= 2 && text[i - 1] == ']' && text[i - 2] == ']') ? "&gt;" : nullptr;
                break;
            case '\r': replacement = "&#xD;"; break;
            case '\'': replacement = attribute ? "&apos;" : nullptr; break;
            case '"': replacement = attribute ? "&quot;" : nullptr; break;
            case '\n': replacement = attribute ? "&#xA;" : nullptr; break;
            case '\t': replacement = attribute ? "&#x9;" : nullptr; break;
            default: break;
        }
        if (replacement) {
            flush(i);
            out.append(replacement);
            plain = ++i;
        } else if (c < 0x20 && c != '\n' && c != '\t') {
            return false;
        } else if (c >= 0x80) {
            const std::size_t length = utf8_sequence(text, i);
            if (length == 0) return false;
            i += length;
        } else {
            ++i;
        }
    }
    flush(text.size());
    return true;
}

}  // namespace

bool append_escaped_attribute(std::string& out, std::string_view text) { return append_escaped<true>(out, text); }

bool append_escaped_text(std::string& out, std::string_view text) { return append_escaped<false>(out, text); }

bool valid_comment_text(std::string_view text) noexcept {
    if (text.find("--") != std::string_view::npos) return false;
    if (!text.empty() && text.back() == '-') return false;
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 && c != '\n' && c != '\t' && c != '\r') return false;
        if (c >= 0x80) {
            const std::size_t length = utf8_sequence(text, i);
            if (length == 0) return false;
            i += length;
        } else {
            ++i;
        }
    }
    return true;
}

}  // namespace osmag::io
