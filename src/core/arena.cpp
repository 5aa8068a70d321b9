#include "osmag/core/arena.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <new>

#include "osmag/core/binary.hpp"

namespace osmag {

void MonotonicArena::ChunkDelete::operator()(std::byte* chunk) const noexcept {
    if (!chunk) return;
    if (mapped)
        ::munmap(chunk, bytes);
    else
        ::operator delete(chunk);
}

// Chunks of 2 MiB or more come from the kernel, not the allocator: only the pages written
// become resident, whatever the process's malloc does with large aligned requests.
std::byte* MonotonicArena::map_chunk(std::size_t bytes) {
    // Reserve a huge page more, then trim both ends to a 2 MiB-aligned range.
    const std::size_t reserved = bytes + huge_page;
    void* p = ::mmap(nullptr, reserved, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    const auto begin = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t aligned = round_up(begin, huge_page);
    if (aligned > begin) ::munmap(p, aligned - begin);
    const std::uintptr_t end = begin + reserved, used_end = aligned + bytes;
    if (end > used_end) ::munmap(reinterpret_cast<void*>(used_end), end - used_end);
    auto* chunk = reinterpret_cast<std::byte*>(aligned);
    advise_huge_pages(chunk, bytes);
    return chunk;
}

std::byte* MonotonicArena::add_chunk(std::size_t bytes) {
    const bool mapped = bytes >= huge_page;
    std::unique_ptr<std::byte, ChunkDelete> chunk(
        mapped ? map_chunk(bytes) : static_cast<std::byte*>(::operator new(bytes)), ChunkDelete{bytes, mapped});
    chunks_.push_back(std::move(chunk));  // freed again if this throws
    return chunks_.back().get();
}

void* MonotonicArena::allocate(std::size_t bytes) {
    if (bytes > static_cast<std::size_t>(-1) / 2) throw std::bad_alloc();
    const std::size_t rounded = round_up(bytes);
    if (rounded > chunk_bytes_) {
        // A chunk of its own, which keeps the current chunk's rest for the next small ones.
        std::byte* block = add_chunk(round_up(rounded, huge_page));
        used_ += rounded;
        return block;
    }
    if (rounded > left_) {
        // Doubling: a small load takes a few small chunks, a large one soon whole ones.
        std::size_t size = next_chunk_;  // at most chunk_bytes_ (at least 2 MiB)
        while (size < rounded) size *= 2;
        size = std::min(size, chunk_bytes_);
        next_chunk_ = std::min(size * 2, chunk_bytes_);
        next_ = add_chunk(size);
        left_ = size;
    }
    void* block = next_;
    next_ += rounded;
    left_ -= rounded;
    used_ += rounded;
    return block;
}

}  // namespace osmag
