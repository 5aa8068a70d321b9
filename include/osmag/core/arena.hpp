// Memory for many small blocks that are written once and freed together: a loaded
// planner's per-area tables. One allocation per block would cost a heap block each and,
// on virtual machines, a page fault per fresh 4 KiB page (5–9 µs on this project's CI
// machines); an arena carves them from a few chunks advised for 2 MiB pages.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace osmag {

/// A read-only array somewhere else (an arena, a block of its owner's): pointer and count.
template <class T>
class ArrayView {
public:
    ArrayView() = default;
    ArrayView(const T* data, std::size_t size) noexcept : data_(data), size_(size) {}
    const T* data() const noexcept { return data_; }
    std::size_t size() const noexcept { return size_; }
    bool empty() const noexcept { return size_ == 0; }
    const T* begin() const noexcept { return data_; }
    const T* end() const noexcept { return data_ + size_; }
    /// Precondition: i < size().
    const T& operator[](std::size_t i) const noexcept { return data_[i]; }
    const T& front() const noexcept { return data_[0]; }
    const T& back() const noexcept { return data_[size_ - 1]; }

private:
    const T* data_ = nullptr;
    std::size_t size_ = 0;
};

/// Bump allocation from chunks that double from 64 KiB up to `chunk_bytes`: the small ones
/// from operator new (so that a process that loads small planners again and again reuses
/// its allocator's memory), the rest mapped from the kernel on 2 MiB boundaries and
/// advised for huge pages under a HugePageAdvice scope (only what is written becomes
/// resident). A block larger than `chunk_bytes` gets a chunk of its own. Nothing is freed
/// before the arena. Not thread-safe: one writer at a time (a loader's thread).
class MonotonicArena {
public:
    static constexpr std::size_t alignment = alignof(std::max_align_t);
    static constexpr std::size_t huge_page = std::size_t{1} << 21;
    static constexpr std::size_t first_chunk = std::size_t{1} << 16;
    /// `bytes` rounded up to a multiple of `unit` (a power of two).
    static constexpr std::size_t round_up(std::size_t bytes, std::size_t unit = alignment) noexcept {
        return (bytes + unit - 1) & ~(unit - 1);
    }
    /// `chunk_bytes` is rounded up to whole 2 MiB pages.
    explicit MonotonicArena(std::size_t chunk_bytes = std::size_t{8} << 20)
        : chunk_bytes_(round_up(chunk_bytes, huge_page)) {}
    MonotonicArena(const MonotonicArena&) = delete;
    MonotonicArena& operator=(const MonotonicArena&) = delete;

    /// `bytes` of uninitialised memory aligned to `alignment`. Throws std::bad_alloc.
    void* allocate(std::size_t bytes);
    /// Bytes handed out so far (with their alignment padding).
    std::size_t bytes_used() const noexcept { return used_; }
    std::size_t chunk_count() const noexcept { return chunks_.size(); }

private:
    struct ChunkDelete {
        std::size_t bytes = 0;
        bool mapped = false;  // else from operator new
        void operator()(std::byte* chunk) const noexcept;
    };
    static std::byte* map_chunk(std::size_t bytes);
    std::byte* add_chunk(std::size_t bytes);
    std::size_t chunk_bytes_;
    std::size_t next_chunk_ = first_chunk;  // the size of the next shared chunk
    std::vector<std::unique_ptr<std::byte, ChunkDelete>> chunks_;
    std::byte* next_ = nullptr;
    std::size_t left_ = 0, used_ = 0;
};

/// A standard allocator over a shared MonotonicArena (std::allocate_shared of many small
/// objects): deallocate does nothing, the arena frees everything when the last holder of
/// it goes (each allocator copy holds it).
template <class T>
class ArenaAllocator {
public:
    using value_type = T;
    static_assert(alignof(T) <= MonotonicArena::alignment, "over-aligned types need their own allocator");
    explicit ArenaAllocator(std::shared_ptr<MonotonicArena> arena) noexcept : arena_(std::move(arena)) {}
    template <class U>
    ArenaAllocator(const ArenaAllocator<U>& other) noexcept : arena_(other.arena()) {}
    T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
        return static_cast<T*>(arena_->allocate(n * sizeof(T)));
    }
    void deallocate(T*, std::size_t) noexcept {}
    const std::shared_ptr<MonotonicArena>& arena() const noexcept { return arena_; }
    template <class U>
    bool operator==(const ArenaAllocator<U>& other) const noexcept { return arena_ == other.arena(); }
    template <class U>
    bool operator!=(const ArenaAllocator<U>& other) const noexcept { return arena_ != other.arena(); }

private:
    std::shared_ptr<MonotonicArena> arena_;
};

}  // namespace osmag
