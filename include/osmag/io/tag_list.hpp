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
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace osmag::io {

namespace detail {
struct TagBlockKeeper;
}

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
/// few tags of an element. Tagless lists allocate nothing. A list owns its block, or views
/// one that a TagBlockViewer's owner keeps alive (a prepared file read in place): copies
/// of a view share it, and a change copies it first. 24 bytes.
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
    TagList(const TagList& other);
    TagList(TagList&& other) noexcept : data_(other.data_), size_(other.size_), capacity_(other.capacity_),
                                        keeper_(other.keeper_) {
        other.forget();
    }
    TagList& operator=(const TagList& other);
    TagList& operator=(TagList&& other) noexcept;
    ~TagList() {
        if (data_) release();
    }

    std::size_t size() const noexcept { return size_ == 0 ? 0 : word(0); }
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
    void clear() noexcept;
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
        const char* text = data_ + text_begin();
        std::uint32_t begin = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t key_end = word(1 + 2 * i);
            if (key_end - begin == key.size() && key.compare(0, key.size(), text + begin, key.size()) == 0) return i;
            begin = word(2 + 2 * i);
        }
        return std::nullopt;
    }

    /// The block itself (count, ends, characters; host byte order), for the prepared file.
    std::string_view packed() const noexcept { return {data_, size_}; }
    /// A list from a copy of a block packed() gave. Throws std::invalid_argument, with what
    /// is wrong, for any other bytes: a count or an end that does not fit, ends out of order.
    static TagList from_packed(std::string_view packed);
    /// Whether the list views a block it does not own (TagBlockViewer).
    bool is_view() const noexcept { return keeper_ != nullptr; }

    friend bool operator==(const TagList& a, const TagList& b) noexcept { return a.packed() == b.packed(); }
    friend bool operator!=(const TagList& a, const TagList& b) noexcept { return !(a == b); }

private:
    friend class TagBlockViewer;
    // Layout: u32 count n, then n * 2 u32 ends (key 0, value 0, key 1, ...) counted from
    // the first character, then the characters. Empty: no bytes at all (size_ 0).
    // Owned: data_ is this list's new char[capacity_]. Viewed: keeper_ is set, capacity_ 0.
    const char* data_ = nullptr;
    std::uint32_t size_ = 0;
    std::uint32_t capacity_ = 0;
    detail::TagBlockKeeper* keeper_ = nullptr;

    std::uint32_t word(std::size_t k) const noexcept {
        std::uint32_t value;
        std::memcpy(&value, data_ + 4 * k, 4);
        return value;
    }
    std::size_t text_begin() const noexcept { return 4 + 8 * size(); }
    /// Key (even k) or value (odd k) number k / 2.
    std::string_view piece(std::size_t k) const noexcept {
        const std::size_t begin = k == 0 ? 0 : word(k), end = word(k + 1);
        return {data_ + text_begin() + begin, end - begin};
    }
    /// The list rebuilt with tag `changed` left out (value null) or its value replaced.
    void rebuild(std::size_t changed, const std::string_view* value);
    /// An owned block of exactly `bytes` (>= size_) holding the list: a view copied.
    void own(std::size_t bytes);
    void release() noexcept;  ///< the block freed or its keeper let go; fields left as they were
    void forget() noexcept { data_ = nullptr, size_ = 0, capacity_ = 0, keeper_ = nullptr; }
};

/// Makes lists that view tag blocks in memory `owner` keeps alive (a prepared planner file
/// read in place) instead of copying each. The lists keep the owner until the last of them
/// goes, through one count of their own (an atomic add per list, no block per list).
class TagBlockViewer {
public:
    explicit TagBlockViewer(std::shared_ptr<const void> owner);
    ~TagBlockViewer();
    TagBlockViewer(const TagBlockViewer&) = delete;
    TagBlockViewer& operator=(const TagBlockViewer&) = delete;
    /// from_packed's checks, then a list that views `packed` (which `owner` keeps in place).
    TagList view(std::string_view packed) const;

private:
    detail::TagBlockKeeper* keeper_;
};

}  // namespace osmag::io
