#include "osmag/core/arena.hpp"

#include <new>

#include "osmag/core/binary.hpp"

namespace osmag {

namespace {
constexpr std::align_val_t chunk_alignment{std::size_t{1} << 21};
}

void MonotonicArena::ChunkDelete::operator()(std::byte* chunk) const noexcept {
    ::operator delete(chunk, chunk_alignment);
}

void* MonotonicArena::allocate(std::size_t bytes) {
    const std::size_t rounded = (bytes + alignment - 1) / alignment * alignment;
    if (rounded < bytes) throw std::bad_alloc();
    if (rounded > left_) {
        const std::size_t size = rounded > chunk_bytes_ ? rounded : chunk_bytes_;
        auto* chunk = static_cast<std::byte*>(::operator new(size, chunk_alignment));
        chunks_.emplace_back(chunk);
        advise_huge_pages(chunk, size);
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
