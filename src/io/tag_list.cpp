// TagList: the packed block and its edits.
#include "osmag/io/tag_list.hpp"

#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>

namespace osmag::io {

namespace {

/// Whether `text` views characters of `packed` (std::less: a total order on pointers).
bool inside_block(const std::string& packed, std::string_view text) {
    const std::less<const char*> before;
    return !text.empty() && !before(text.data(), packed.data()) && before(text.data(), packed.data() + packed.size());
}

void put_word(std::string& packed, std::size_t at, std::uint32_t value) { std::memcpy(&packed[at], &value, 4); }

std::uint32_t checked_end(std::size_t end) {
    if (end > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("tags: more than 4 GiB of text");
    return static_cast<std::uint32_t>(end);
}

}  // namespace

TagList::TagList(std::initializer_list<TagView> tags) {
    std::size_t characters = 0;
    for (const TagView& tag : tags) characters += tag.key.size() + tag.value.size();
    reserve(tags.size(), characters);
    for (const TagView& tag : tags) push_back(tag);
}

TagView TagList::at(std::size_t i) const {
    if (i >= size()) throw std::out_of_range("tag " + std::to_string(i) + " of " + std::to_string(size()));
    return (*this)[i];
}

void TagList::reserve(std::size_t tags, std::size_t characters) {
    packed_.reserve(packed_.size() + (packed_.empty() ? 4 : 0) + 8 * tags + characters);
}

void TagList::push_back(TagView tag) {
    // The views may point into this list: copy them out before the block moves.
    if (inside_block(packed_, tag.key) || inside_block(packed_, tag.value)) {
        const std::string key(tag.key), value(tag.value);
        return push_back({key, value});
    }
    if (packed_.empty()) packed_.assign(4, '\0');
    const std::size_t n = size(), text = packed_.size() - text_begin();
    const std::uint32_t key_end = checked_end(text + tag.key.size());
    const std::uint32_t value_end = checked_end(key_end + tag.value.size());
    packed_.insert(text_begin(), 8, '\0');  // the ends move the text along
    put_word(packed_, 4 + 8 * n, key_end);
    put_word(packed_, 8 + 8 * n, value_end);
    put_word(packed_, 0, static_cast<std::uint32_t>(n + 1));
    packed_.append(tag.key).append(tag.value);
}

void TagList::rebuild(std::size_t changed, const std::string_view* value) {
    TagList next;
    const std::size_t n = size();
    next.reserve(n, packed_.size() - text_begin());  // the characters: no room left over
    for (std::size_t i = 0; i < n; ++i) {
        if (i != changed) next.push_back((*this)[i]);
        else if (value) next.push_back({(*this)[i].key, *value});
    }
    packed_ = std::move(next.packed_);
}

void TagList::set_value(std::size_t i, std::string_view value) {
    if ((*this)[i].value == value) return;
    const std::string copy(value);  // the value may be a view of this list
    const std::string_view text = copy;
    rebuild(i, &text);
}

void TagList::erase(std::size_t i) { rebuild(i, nullptr); }

void TagList::shrink_to_fit() { packed_.shrink_to_fit(); }

TagList TagList::from_packed(std::string packed) {
    TagList list;
    list.packed_ = std::move(packed);
    if (list.packed_.empty()) return list;
    if (list.packed_.size() < 4) throw std::invalid_argument("tags: a block shorter than its count");
    const std::size_t n = list.word(0);
    if (n == 0) throw std::invalid_argument("tags: an empty list stored as a block");
    if (n > (list.packed_.size() - 4) / 8) throw std::invalid_argument("tags: more ends than the block holds");
    const std::size_t text = list.packed_.size() - list.text_begin();
    std::uint32_t previous = 0;
    for (std::size_t k = 1; k <= 2 * n; ++k) {
        const std::uint32_t end = list.word(k);
        if (end < previous || end > text) throw std::invalid_argument("tags: ends out of order or past the text");
        previous = end;
    }
    if (previous != text) throw std::invalid_argument("tags: characters after the last value");
    return list;
}

}  // namespace osmag::io
