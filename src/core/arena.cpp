#include "osmag/core/arena.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <new>

#include "osmag/core/binary.hpp"

namespace osmag {

namespace {

constexpr std::size_t huge_page = std::size_t{1} << 21;

// Chunks come from the kernel, not the allocator: only the pages written become resident,
// whatever the process's malloc does with large aligned requests.
std::size_t mapped_size(std::size_t bytes) { return (bytes + huge_page - 1) / huge_page * huge_page; }

}  // namespace

void MonotonicArena::ChunkDelete::operator()(std::byte* chunk) const noexcept {
    if (chunk) ::munmap(chunk, bytes);
}

std::byte* MonotonicArena::map_chunk(std::size_t bytes) {
    // Reserve a huge page more, then trim both ends to a 2 MiB-aligned range.
    const std::size_t reserved = bytes + huge_page;
    void* p = ::mmap(nullptr, reserved, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    const auto begin = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t aligned = (begin + huge_page - 1) & ~std::uintptr_t{huge_page - 1};
    if (aligned > begin) ::munmap(p, aligned - begin);
    const std::uintptr_t end = begin + reserved, used_end = aligned + bytes;
    if (end > used_end) ::munmap(reinterpret_cast<void*>(used_end), end - used_end);
    auto* chunk = reinterpret_cast<std::byte*>(aligned);
    advise_huge_pages(chunk, bytes);
    return chunk;
}

void* MonotonicArena::allocate(std::size_t bytes) {
    const std::size_t rounded = (bytes + alignment - 1) / alignment * alignment;
    if (rounded < bytes) throw std::bad_alloc();
    if (rounded > left_) {
        const std::size_t size = rounded > chunk_bytes_ ? mapped_size(rounded) : chunk_bytes_;
        std::byte* chunk = map_chunk(size);
        chunks_.emplace_back(chunk, ChunkDelete{size});
        // A block of its own keeps the current chunk's rest for the next small ones.
        if (size != chunk_bytes_) {
            used_ += rounded;
            return chunk;
        }
        next_ = chunk;
        left_ = size;
    }
    void* block = next_;
    next_ += rounded;
    left_ -= rounded;
    used_ += rounded;
    return block;
}

}  // namespace osmag
