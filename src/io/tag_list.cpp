// TagList: the packed block, its edits, its copies; TagBlockViewer's shared keeper.
#include "osmag/io/tag_list.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>

namespace osmag::io {

namespace detail {

/// What viewed lists share: the owner of their bytes, and how many hold it (the viewer
/// counts as one).
struct TagBlockKeeper {
    std::atomic<std::size_t> holders{1};
    std::shared_ptr<const void> owner;
};

}  // namespace detail

namespace {

/// One holder fewer; the keeper (and its hold on the owner) goes with the last.
void let_go(detail::TagBlockKeeper* keeper) noexcept {
    if (keeper->holders.fetch_sub(1, std::memory_order_acq_rel) == 1) delete keeper;
}

constexpr std::size_t max_block = std::numeric_limits<std::uint32_t>::max();

/// Whether `text` views characters of `block` (std::less: a total order on pointers).
bool inside_block(std::string_view block, std::string_view text) {
    const std::less<const char*> before;
    return !text.empty() && !block.empty() && !before(text.data(), block.data()) &&
           before(text.data(), block.data() + block.size());
}

void put_word(char* block, std::size_t at, std::uint32_t value) { std::memcpy(block + at, &value, 4); }

std::uint32_t read_word(std::string_view block, std::size_t k) {
    std::uint32_t value;
    std::memcpy(&value, block.data() + 4 * k, 4);
    return value;
}

std::uint32_t checked_end(std::size_t end) {
    if (end > max_block) throw std::length_error("tags: more than 4 GiB of text");
    return static_cast<std::uint32_t>(end);
}

/// Throws std::invalid_argument unless `block` is one that TagList::packed can give.
void check_block(std::string_view block) {
    if (block.empty()) return;
    if (block.size() > max_block) throw std::invalid_argument("tags: a block of more than 4 GiB");
    if (block.size() < 4) throw std::invalid_argument("tags: a block shorter than its count");
    const std::size_t n = read_word(block, 0);
    if (n == 0) throw std::invalid_argument("tags: an empty list stored as a block");
    if (n > (block.size() - 4) / 8) throw std::invalid_argument("tags: more ends than the block holds");
    const std::size_t text = block.size() - (4 + 8 * n);
    std::uint32_t previous = 0;
    for (std::size_t k = 1; k <= 2 * n; ++k) {
        const std::uint32_t end = read_word(block, k);
        if (end < previous || end > text) throw std::invalid_argument("tags: ends out of order or past the text");
        previous = end;
    }
    if (previous != text) throw std::invalid_argument("tags: characters after the last value");
}

}  // namespace

TagList::TagList(std::initializer_list<TagView> tags) {
    std::size_t characters = 0;
    for (const TagView& tag : tags) characters += tag.key.size() + tag.value.size();
    reserve(tags.size(), characters);
    for (const TagView& tag : tags) push_back(tag);
}

TagList::TagList(const TagList& other) {
    if (other.keeper_) {
        other.keeper_->holders.fetch_add(1, std::memory_order_relaxed);
        data_ = other.data_, size_ = other.size_, keeper_ = other.keeper_;
    } else if (other.size_ > 0) {
        char* block = new char[other.size_];
        std::memcpy(block, other.data_, other.size_);
        data_ = block, size_ = other.size_, capacity_ = other.size_;
    }
}

TagList& TagList::operator=(const TagList& other) {
    if (this != &other) *this = TagList(other);
    return *this;
}

TagList& TagList::operator=(TagList&& other) noexcept {
    if (this == &other) return *this;
    if (data_) release();
    data_ = other.data_, size_ = other.size_, capacity_ = other.capacity_, keeper_ = other.keeper_;
    other.forget();
    return *this;
}

void TagList::release() noexcept {
    if (keeper_) let_go(keeper_);
    else delete[] const_cast<char*>(data_);  // owned: this list's new char[]
}

void TagList::own(std::size_t bytes) {
    char* block = new char[bytes];
    if (size_ > 0) std::memcpy(block, data_, size_);
    const std::uint32_t size = size_;
    if (data_) release();
    data_ = block, size_ = size, capacity_ = static_cast<std::uint32_t>(bytes), keeper_ = nullptr;
}

void TagList::clear() noexcept {
    if (keeper_) {
        release();
        forget();
    }
    size_ = 0;  // an owned block is kept for what comes next
}

TagView TagList::at(std::size_t i) const {
    if (i >= size()) throw std::out_of_range("tag " + std::to_string(i) + " of " + std::to_string(size()));
    return (*this)[i];
}

void TagList::reserve(std::size_t tags, std::size_t characters) {
    const std::size_t bytes = (size_ == 0 ? 4 : size_) + 8 * tags + characters;
    if (bytes > max_block) throw std::length_error("tags: more than 4 GiB of text");
    if (keeper_ || bytes > capacity_) own(std::max<std::size_t>(bytes, size_));
}

void TagList::push_back(TagView tag) {
    // The views may point into this list: copy them out before the block moves.
    if (inside_block(packed(), tag.key) || inside_block(packed(), tag.value)) {
        const std::string key(tag.key), value(tag.value);
        return push_back({key, value});
    }
    const std::size_t n = size(), old_size = size_ == 0 ? 4 : size_, text = old_size - (4 + 8 * n);
    const std::uint32_t key_end = checked_end(text + tag.key.size());
    const std::uint32_t value_end = checked_end(key_end + tag.value.size());
    const std::size_t new_size = old_size + 8 + tag.key.size() + tag.value.size();
    if (new_size > max_block) throw std::length_error("tags: more than 4 GiB of text");
    if (keeper_ || new_size > capacity_) own(std::max(new_size, std::min(2 * std::size_t{capacity_}, max_block)));
    char* block = const_cast<char*>(data_);  // owned now
    if (size_ == 0) put_word(block, 0, 0);
    const std::size_t ends_end = 4 + 8 * n;  // the ends move the text along
    std::memmove(block + ends_end + 8, block + ends_end, old_size - ends_end);
    put_word(block, ends_end, key_end);
    put_word(block, ends_end + 4, value_end);
    put_word(block, 0, static_cast<std::uint32_t>(n + 1));
    std::memcpy(block + old_size + 8, tag.key.data(), tag.key.size());
    std::memcpy(block + old_size + 8 + tag.key.size(), tag.value.data(), tag.value.size());
    size_ = static_cast<std::uint32_t>(new_size);
}

void TagList::rebuild(std::size_t changed, const std::string_view* value) {
    TagList next;
    const std::size_t n = size();
    next.reserve(n, size_ - text_begin());  // the characters: no room left over
    for (std::size_t i = 0; i < n; ++i) {
        if (i != changed) next.push_back((*this)[i]);
        else if (value) next.push_back({(*this)[i].key, *value});
    }
    if (next.size() == 0) next.shrink_to_fit();  // no block for no tags
    *this = std::move(next);
}

void TagList::set_value(std::size_t i, std::string_view value) {
    if ((*this)[i].value == value) return;
    const std::string copy(value);  // the value may be a view of this list
    const std::string_view text = copy;
    rebuild(i, &text);
}

void TagList::erase(std::size_t i) { rebuild(i, nullptr); }

void TagList::shrink_to_fit() {
    if (keeper_ || capacity_ == size_) return;
    if (size_ == 0) {
        release();
        forget();
        return;
    }
    own(size_);
}

TagList TagList::from_packed(std::string_view packed) {
    check_block(packed);
    TagList list;
    if (!packed.empty()) {
        list.own(packed.size());
        std::memcpy(const_cast<char*>(list.data_), packed.data(), packed.size());
        list.size_ = static_cast<std::uint32_t>(packed.size());
    }
    return list;
}

TagBlockViewer::TagBlockViewer(std::shared_ptr<const void> owner) : keeper_(new detail::TagBlockKeeper) {
    keeper_->owner = std::move(owner);
}

TagBlockViewer::~TagBlockViewer() { let_go(keeper_); }

TagList TagBlockViewer::view(std::string_view packed) const {
    check_block(packed);
    TagList list;
    if (packed.empty()) return list;
    keeper_->holders.fetch_add(1, std::memory_order_relaxed);
    list.data_ = packed.data(), list.size_ = static_cast<std::uint32_t>(packed.size()), list.keeper_ = keeper_;
    return list;
}

}  // namespace osmag::io
