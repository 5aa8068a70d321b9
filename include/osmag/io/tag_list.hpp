// An element's tags, packed: one block holding the count, where each key and value ends,
// and their characters. A campus way's seven tags take about 200 bytes this way, against
// 7 × 64 (two std::strings each) and a block per long string: the tags were the largest
// part of a big map's document in memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>

namespace osmag::io {

/// A tag as a list hands it out: views of the list's characters, valid until the list
/// changes or goes away.
struct TagView {
    std::string_view key;
    std::string_view value;
    friend bool operator==(const TagView& a, const TagView& b) noexcept { return a.key == b.key && a.value == b.value; }
    friend bool operator!=(const TagView& a, const TagView& b) noexcept { return !(a == b); }
};

/// A tag that owns its text, for building tags apart from a list.
struct Tag {
    std::string key;
    std::string value;
    operator TagView() const noexcept { return {key, value}; }  // NOLINT: a Tag is a TagView
};

/// Tags in order, keys not necessarily unique (a file's duplicates are kept). Reading is
/// O(1) per tag; every change rewrites the block, O(size of the list), which suits the
/// few tags of an element. Tagless lists allocate nothing.
class TagList {
public:
    class const_iterator {
    public:
        using iterator_category = std::random_access_iterator_tag;
        using value_type = TagView;
        using difference_type = std::ptrdiff_t;
        using pointer = void;
        using reference = TagView;
        struct Arrow {
            TagView tag;
            const TagView* operator->() const noexcept { return &tag; }
        };
        const_iterator() = default;
        TagView operator*() const { return (*list_)[index_]; }
        Arrow operator->() const { return {(*list_)[index_]}; }
        TagView operator[](difference_type k) const { return (*list_)[index_ + static_cast<std::size_t>(k)]; }
        const_iterator& operator++() noexcept { return ++index_, *this; }
        const_iterator operator++(int) noexcept { return {list_, index_++}; }
        const_iterator& operator--() noexcept { return --index_, *this; }
        const_iterator operator--(int) noexcept { return {list_, index_--}; }
        const_iterator& operator+=(difference_type k) noexcept { return index_ += static_cast<std::size_t>(k), *this; }
        const_iterator& operator-=(difference_type k) noexcept { return index_ -= static_cast<std::size_t>(k), *this; }
        friend const_iterator operator+(const_iterator it, difference_type k) noexcept { return it += k; }
        friend const_iterator operator+(difference_type k, const_iterator it) noexcept { return it += k; }
        friend const_iterator operator-(const_iterator it, difference_type k) noexcept { return it -= k; }
        friend difference_type operator-(const const_iterator& a, const const_iterator& b) noexcept {
            return static_cast<difference_type>(a.index_) - static_cast<difference_type>(b.index_);
        }
        friend bool operator==(const const_iterator& a, const const_iterator& b) noexcept {
            return a.index_ == b.index_;
        }
        friend bool operator!=(const const_iterator& a, const const_iterator& b) noexcept { return !(a == b); }
        friend bool operator<(const const_iterator& a, const const_iterator& b) noexcept {
            return a.index_ < b.index_;
        }
        friend bool operator>(const const_iterator& a, const const_iterator& b) noexcept { return b < a; }
        friend bool operator<=(const const_iterator& a, const const_iterator& b) noexcept { return !(b < a); }
        friend bool operator>=(const const_iterator& a, const const_iterator& b) noexcept { return !(a < b); }
        /// The position in the list.
        std::size_t index() const noexcept { return index_; }

    private:
        friend class TagList;
        const_iterator(const TagList* list, std::size_t index) noexcept : list_(list), index_(index) {}
        const TagList* list_ = nullptr;
        std::size_t index_ = 0;
    };
    using iterator = const_iterator;
    using value_type = TagView;
    using size_type = std::size_t;

    TagList() = default;
    TagList(std::initializer_list<TagView> tags);

    std::size_t size() const noexcept { return packed_.empty() ? 0 : word(0); }
    bool empty() const noexcept { return size() == 0; }
    /// Precondition: i < size().
    TagView operator[](std::size_t i) const noexcept { return {piece(2 * i), piece(2 * i + 1)}; }
    /// Throws std::out_of_range when i >= size().
    TagView at(std::size_t i) const;
    TagView front() const noexcept { return (*this)[0]; }
    TagView back() const noexcept { return (*this)[size() - 1]; }
    const_iterator begin() const noexcept { return {this, 0}; }
    const_iterator end() const noexcept { return {this, size()}; }

    /// Appends a tag. Throws std::length_error past 4 GiB of text.
    void push_back(TagView tag);
    void emplace_back(std::string_view key, std::string_view value) { push_back({key, value}); }
    /// Replaces the value of tag i. Precondition: i < size().
    void set_value(std::size_t i, std::string_view value);
    /// Removes tag i, moving the later ones up. Precondition: i < size().
    void erase(std::size_t i);
    void clear() noexcept { packed_.clear(); }
    /// Room for `tags` more tags of `characters` more characters in all.
    void reserve(std::size_t tags, std::size_t characters);
    /// Gives back the room that appending left over.
    void shrink_to_fit();

    /// The value of the first tag with `key`, or nullopt. O(size).
    std::optional<std::string_view> find(std::string_view key) const noexcept {
        if (const auto i = position(key)) return piece(2 * *i + 1);
        return std::nullopt;
    }
    /// The position of the first tag with `key`, or nullopt. O(size). Inline: cost models
    /// look tags up for every segment a query measures.
    std::optional<std::size_t> position(std::string_view key) const noexcept {
        const std::size_t n = size();
        if (n == 0) return std::nullopt;
        const char* text = packed_.data() + text_begin();
        std::uint32_t begin = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t key_end = word(1 + 2 * i);
            if (key_end - begin == key.size() && key.compare(0, key.size(), text + begin, key.size()) == 0) return i;
            begin = word(2 + 2 * i);
        }
        return std::nullopt;
    }

    /// The block itself (count, ends, characters; host byte order), for the prepared file.
    const std::string& packed() const noexcept { return packed_; }
    /// A list from a block packed() gave. Throws std::invalid_argument, with what is wrong,
    /// for any other bytes: a count or an end that does not fit, ends out of order.
    static TagList from_packed(std::string packed);

    friend bool operator==(const TagList& a, const TagList& b) noexcept { return a.packed_ == b.packed_; }
    friend bool operator!=(const TagList& a, const TagList& b) noexcept { return !(a == b); }

private:
    // Layout: u32 count n, then n * 2 u32 ends (key 0, value 0, key 1, ...) counted from
    // the first character, then the characters. Empty: no bytes at all.
    std::string packed_;

    std::uint32_t word(std::size_t k) const noexcept {
        std::uint32_t value;
        std::memcpy(&value, packed_.data() + 4 * k, 4);
        return value;
    }
    std::size_t text_begin() const noexcept { return 4 + 8 * size(); }
    /// Key (even k) or value (odd k) number k / 2.
    std::string_view piece(std::size_t k) const noexcept {
        const std::size_t begin = k == 0 ? 0 : word(k), end = word(k + 1);
        return std::string_view(packed_).substr(text_begin() + begin, end - begin);
    }
    /// The list rebuilt with tag `changed` left out (value null) or its value replaced.
    void rebuild(std::size_t changed, const std::string_view* value);
};

}  // namespace osmag::io
