// An immutable array that either owns its elements or views memory something else keeps
// alive (the prepared planner file's mapping: core/binary.hpp, BinaryReader::get_shared).
// A loaded planner's largest tables are read in place this way instead of being copied
// into fresh memory, which on virtual machines costs a page fault per 4 KiB page.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "osmag/core/arena.hpp"

namespace osmag {

/// Read like a const vector, replaced whole. Copies share the elements (they never
/// change). O(1) copy; constructing from a vector moves it.
template <class T>
class SharedArray {
public:
    SharedArray() = default;
    /// Owns `values` (moved, not copied).
    explicit SharedArray(std::vector<T> values) {
        auto owned = std::make_shared<const std::vector<T>>(std::move(values));
        view_ = ArrayView<T>(owned->data(), owned->size());
        owner_ = std::move(owned);
    }
    /// Views `view`, whose memory `owner` keeps alive.
    SharedArray(ArrayView<T> view, std::shared_ptr<const void> owner) noexcept
        : view_(view), owner_(std::move(owner)) {}

    const T* data() const noexcept { return view_.data(); }
    std::size_t size() const noexcept { return view_.size(); }
    bool empty() const noexcept { return view_.empty(); }
    const T* begin() const noexcept { return view_.begin(); }
    const T* end() const noexcept { return view_.end(); }
    /// Precondition: i < size().
    const T& operator[](std::size_t i) const noexcept { return view_[i]; }
    const T& at(std::size_t i) const {
        if (i >= size()) throw std::out_of_range("SharedArray::at: index out of range");
        return view_[i];
    }
    /// Element by element.
    friend bool operator==(const SharedArray& a, const SharedArray& b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end());
    }
    friend bool operator!=(const SharedArray& a, const SharedArray& b) { return !(a == b); }

private:
    ArrayView<T> view_;
    std::shared_ptr<const void> owner_;  ///< what holds the elements (for an owned vector, it)
};

}  // namespace osmag
