// The arena a loaded planner's per-area tables live in (core/arena.hpp): aligned,
// disjoint blocks carved from doubling chunks (2 MiB-aligned from 2 MiB on), large blocks
// on their own, objects made through ArenaAllocator destroyed with their last owner, the
// arena with the last.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

#include "osmag/core/arena.hpp"

using osmag::ArenaAllocator;
using osmag::ArrayView;
using osmag::MonotonicArena;

namespace {

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

struct Counted {
    explicit Counted(int* destroyed) : destroyed_(destroyed) {}
    ~Counted() { ++*destroyed_; }
    Counted(const Counted&) = delete;
    Counted& operator=(const Counted&) = delete;
    int* destroyed_;
    double payload[3] = {1, 2, 3};
};

}  // namespace

TEST_CASE("arena: blocks are aligned, disjoint and packed into chunks", "[core][arena]") {
    MonotonicArena arena(1 << 16);
    std::vector<std::pair<std::uintptr_t, std::size_t>> blocks;
    for (std::size_t bytes : {1u, 15u, 16u, 17u, 100u, 4000u, 1u}) {
        void* block = arena.allocate(bytes);
        CHECK(address(block) % MonotonicArena::alignment == 0);
        std::memset(block, 0xab, bytes);  // writable, all of it (ASan checks the bounds)
        blocks.emplace_back(address(block), bytes);
    }
    // 1 → 16, 15 → 16, 16, 17 → 32, 100 → 112, 4000, 1 → 16 bytes, in one chunk.
    CHECK(arena.bytes_used() == 16 + 16 + 16 + 32 + 112 + 4000 + 16);
    CHECK(arena.chunk_count() == 1);
    std::sort(blocks.begin(), blocks.end());
    for (std::size_t k = 1; k < blocks.size(); ++k)
        CHECK(blocks[k - 1].first + blocks[k - 1].second <= blocks[k].first);
}

TEST_CASE("arena: chunks double from 64 KiB, those of 2 MiB and more on 2 MiB boundaries", "[core][arena]") {
    constexpr std::size_t block = std::size_t{1} << 16, huge = std::size_t{1} << 21;
    MonotonicArena arena;  // chunks up to 8 MiB
    // Chunk k (from 1) holds 2^(k-1) blocks of 64 KiB, up to 128 in the 8 MiB ones: 64 KiB,
    // 128 KiB, …, 1 MiB from operator new, then 2, 4, 8, 8 MiB mapped.
    std::vector<std::uintptr_t> starts;  // the first block of each chunk
    for (std::size_t k = 0; k < 383; ++k) {
        const std::size_t before = arena.chunk_count();
        void* p = arena.allocate(block);
        std::memset(p, 0x5a, block);
        if (arena.chunk_count() != before) starts.push_back(address(p));
    }
    REQUIRE(starts.size() == 9);
    CHECK(arena.bytes_used() == 383 * block);
    for (std::size_t k = 5; k < starts.size(); ++k) CHECK(starts[k] % huge == 0);
    // One more block starts a tenth chunk (the ninth's 128 blocks are used up).
    arena.allocate(1);
    CHECK(arena.chunk_count() == 10);
}

TEST_CASE("arena: a block larger than a chunk gets its own, the current chunk goes on", "[core][arena]") {
    constexpr std::size_t chunk = std::size_t{1} << 21;
    MonotonicArena arena(1);  // rounded up to one 2 MiB page
    auto* first = static_cast<char*>(arena.allocate(64));
    void* big = arena.allocate(3 * chunk / 2);
    std::memset(big, 1, 3 * chunk / 2);
    CHECK(address(big) % chunk == 0);
    auto* next = static_cast<char*>(arena.allocate(64));
    CHECK(arena.chunk_count() == 2);
    CHECK(next == first + 64);  // still carved from the first chunk
    // A block that does not fit the rest of the chunk starts a new one.
    void* last = arena.allocate(chunk - 100);
    std::memset(last, 2, chunk - 100);
    CHECK(arena.chunk_count() == 3);
    CHECK(arena.bytes_used() == 64 + 3 * chunk / 2 + 64 + (chunk - 96));
}

TEST_CASE("arena: objects made through its allocator die with their last owner", "[core][arena]") {
    int destroyed = 0;
    std::weak_ptr<MonotonicArena> watch;
    {
        auto arena = std::make_shared<MonotonicArena>();
        watch = arena;
        auto a = std::allocate_shared<Counted>(ArenaAllocator<Counted>(arena), &destroyed);
        auto b = std::allocate_shared<Counted>(ArenaAllocator<Counted>(arena), &destroyed);
        CHECK(arena->bytes_used() > 0);
        arena.reset();
        // The objects hold the arena alive.
        CHECK_FALSE(watch.expired());
        CHECK(a->payload[2] == 3);
        a.reset();
        CHECK(destroyed == 1);
        CHECK_FALSE(watch.expired());
    }
    CHECK(destroyed == 2);
    CHECK(watch.expired());
}

TEST_CASE("array view: a pointer and a count", "[core][arena]") {
    const std::vector<int> values{4, 5, 6};
    const ArrayView<int> view(values.data(), values.size());
    CHECK(view.size() == 3);
    CHECK(view.front() == 4);
    CHECK(view.back() == 6);
    CHECK(view[1] == 5);
    CHECK(std::vector<int>(view.begin(), view.end()) == values);
    CHECK(ArrayView<int>().empty());
}
