// The binary archive's reader and writer (core/binary.hpp): values come back as written,
// sections bound their readers, a short input is an ArchiveError; large tables are
// advised for huge pages before they are first written when a HugePageAdvice scope asks;
// aligned arrays are viewed in place when a keeper keeps the bytes (SharedArray).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "osmag/core/binary.hpp"
#include "support/support.hpp"

using osmag::ArchiveError;
using osmag::BinaryReader;
using osmag::BinaryWriter;

namespace {

// The VmFlags of the mapping of /proc/self/smaps that holds `address`, or "" when none does.
std::string vm_flags_at(const void* address) {
    std::ifstream smaps("/proc/self/smaps");
    const auto at = reinterpret_cast<std::uintptr_t>(address);
    bool inside = false;
    for (std::string line; std::getline(smaps, line);) {
        std::uintptr_t begin = 0, end = 0;
        char dash = 0;
        std::istringstream range(line);
        if (range >> std::hex >> begin >> dash >> end && dash == '-') inside = begin <= at && at < end;
        else if (inside && line.rfind("VmFlags:", 0) == 0) return line;
    }
    return "";
}

bool transparent_huge_pages_available() {
    std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string text;
    return std::getline(mode, text) && text.find("[never]") == std::string::npos;
}

}  // namespace

TEST_CASE("binary archive: what is written is read back", "[core][binary]") {
    BinaryWriter out;
    const std::size_t opened = out.begin_section("TEST");
    out.put<std::uint32_t>(7);
    out.put_vector(std::vector<double>{1.5, -2.0, 1e300});
    out.put_string("osmAG:areaType");
    out.put_bool(true);
    out.end_section(opened);
    const std::string& bytes = out.bytes();
    CHECK(bytes.size() == 4 + 8 + 4 + (4 + 24) + (4 + 14) + 1);

    BinaryReader file(bytes.data(), bytes.size(), "test");
    BinaryReader in = file.section("TEST");
    CHECK(in.get<std::uint32_t>("seven") == 7);
    CHECK(in.get_vector<double>("values") == std::vector<double>{1.5, -2.0, 1e300});
    CHECK(in.get_string("text") == "osmAG:areaType");
    CHECK(in.get_bool("flag"));
    in.expect_end();
    file.expect_end();
    // Cut one byte short: the last read fails with what it was reading.
    BinaryReader cut(bytes.data() + 12, bytes.size() - 13, "cut");
    cut.get<std::uint32_t>("seven");
    cut.get_vector<double>("values");
    cut.get_string("text");
    CHECK_THROWS_WITH(cut.get_bool("flag"), Catch::Contains("flag"));
    // A count larger than the bytes left is refused before anything is allocated.
    BinaryReader counts(bytes.data() + 12, 4, "count");
    CHECK_THROWS_AS(counts.get_vector<double>("values"), ArchiveError);
}

TEST_CASE("binary archive: huge-page advice is asked for per thread, in nested scopes", "[core][binary]") {
    CHECK_FALSE(osmag::HugePageAdvice::enabled());
    {
        const osmag::HugePageAdvice on(true);
        CHECK(osmag::HugePageAdvice::enabled());
        {
            const osmag::HugePageAdvice off(false);
            CHECK_FALSE(osmag::HugePageAdvice::enabled());
        }
        CHECK(osmag::HugePageAdvice::enabled());
        bool elsewhere = true;
        std::thread([&] { elsewhere = osmag::HugePageAdvice::enabled(); }).join();
        CHECK_FALSE(elsewhere);
    }
    CHECK_FALSE(osmag::HugePageAdvice::enabled());
}

TEST_CASE("binary archive: large tables are read into huge-page advised memory when asked", "[core][binary]") {
    // 6 MiB of doubles: the block holds at least one whole 2 MiB page.
    const std::vector<double> values(6u << 17, 0.25);
    BinaryWriter out;
    out.put_vector(values);
    const auto read_table = [&](bool huge) {
        const osmag::HugePageAdvice advice(huge);
        BinaryReader in(out.bytes().data(), out.bytes().size(), "big");
        return in.get_vector<double>("values");
    };
    const auto plain = read_table(false), advised = read_table(true);
    CHECK(plain == values);
    CHECK(advised == values);
    // Small blocks and null pointers are left alone.
    const osmag::HugePageAdvice advice(true);
    osmag::advise_huge_pages(nullptr, 1u << 30);
    std::vector<int> small;
    osmag::reserve_huge(small, 100);
    CHECK(small.capacity() >= 100);
    CHECK(small.empty());
    if (!transparent_huge_pages_available()) OSMAG_SKIP_TEST("transparent huge pages are off on this machine");
    // The mapping that holds the table's first whole 2 MiB page is marked for huge pages
    // when the read asked for it, and only then.
    const auto flags_of = [](const std::vector<double>& table) {
        const auto begin = reinterpret_cast<std::uintptr_t>(table.data());
        const std::uintptr_t huge = std::uintptr_t{1} << 21, first = (begin + huge - 1) & ~(huge - 1);
        return vm_flags_at(reinterpret_cast<const void*>(first));
    };
    INFO(flags_of(advised) + " / " + flags_of(plain));
    CHECK(flags_of(advised).find(" hg") != std::string::npos);
    CHECK(flags_of(plain).find(" hg") == std::string::npos);
}

TEST_CASE("binary: a checksum taken in pieces equals the one of the whole", "[core][binary]") {
    std::string bytes;
    for (int i = 0; i < 5000; ++i) bytes += static_cast<char>(i * 7919 % 251);
    for (const std::size_t piece : {std::size_t{1}, std::size_t{31}, std::size_t{256}, std::size_t{4999}}) {
        osmag::StreamingChecksum64 checksum;
        for (std::size_t at = 0; at < bytes.size(); at += piece)
            checksum.update(bytes.data() + at, std::min(piece, bytes.size() - at));
        CHECK(checksum.digest() == osmag::checksum64(bytes.data(), bytes.size()));
    }
    CHECK(osmag::StreamingChecksum64().digest() == osmag::checksum64("", 0));
    CHECK(osmag::checksum64("a", 1) != osmag::checksum64("b", 1));
}

TEST_CASE("shared array: owns a vector or views kept memory, copies share", "[core][binary]") {
    std::vector<double> values{1.0, 2.5, -3.0};
    const double* where = values.data();
    const osmag::SharedArray<double> owned(std::move(values));
    CHECK(owned.data() == where);  // moved, not copied
    REQUIRE(owned.size() == 3);
    CHECK(owned[1] == 2.5);
    CHECK(owned.at(2) == -3.0);
    CHECK_THROWS_AS(owned.at(3), std::out_of_range);
    const auto copy = owned;
    CHECK(copy.data() == where);
    const auto keeper = std::make_shared<std::vector<double>>(std::vector<double>{1.0, 2.5, -3.0});
    const osmag::SharedArray<double> viewed(osmag::ArrayView<double>(keeper->data(), keeper->size()), keeper);
    CHECK(viewed.data() == keeper->data());
    CHECK(keeper.use_count() == 2);
    CHECK(viewed == owned);
    CHECK(viewed != osmag::SharedArray<double>(std::vector<double>{1.0, 2.5}));
    CHECK(osmag::SharedArray<int>().empty());
}

TEST_CASE("binary archive: aligned arrays are viewed in place when the bytes are kept", "[core][binary]") {
    BinaryWriter out;
    out.put<std::uint8_t>(9);  // so that the array needs padding
    out.put_shared(std::vector<double>{0.5, 1e300}.data(), 2);
    out.put<std::uint8_t>(7);
    // The count at 1..4, zeros up to byte 8 from the start, the elements at 8.
    REQUIRE(out.bytes().size() == 1 + 4 + 3 + 16 + 1);
    CHECK(out.bytes().substr(5, 3) == std::string(3, '\0'));
    // Kept and aligned (a std::uint64_t buffer): viewed.
    const auto kept = std::make_shared<std::vector<std::uint64_t>>(4);
    std::memcpy(kept->data(), out.bytes().data(), out.bytes().size());
    const char* data = reinterpret_cast<const char*>(kept->data());
    BinaryReader in(data, out.bytes().size(), "kept", 0, kept);
    CHECK(in.get<std::uint8_t>("nine") == 9);
    const auto viewed = in.get_shared<double>("values");
    CHECK(in.get<std::uint8_t>("seven") == 7);
    CHECK(reinterpret_cast<const char*>(viewed.data()) == data + 8);
    CHECK(viewed == osmag::SharedArray<double>(std::vector<double>{0.5, 1e300}));
    // The same bytes not kept, or kept but misaligned in memory: copied.
    BinaryReader loose(data, out.bytes().size(), "loose");
    loose.get<std::uint8_t>("nine");
    const auto copied = loose.get_shared<double>("values");
    CHECK(reinterpret_cast<const char*>(copied.data()) != data + 8);
    CHECK(copied == viewed);
    const auto shifted = std::make_shared<std::string>(" " + out.bytes());
    BinaryReader odd(shifted->data() + 1, out.bytes().size(), "odd", 0, shifted);
    odd.get<std::uint8_t>("nine");
    CHECK(reinterpret_cast<const char*>(odd.get_shared<double>("values").data()) != shifted->data() + 9);
    // Copied into an arena when one is given: the arena keeps them.
    const auto arena = std::make_shared<osmag::MonotonicArena>();
    BinaryReader into_arena(data, out.bytes().size(), "arena");
    into_arena.get<std::uint8_t>("nine");
    const auto in_arena = into_arena.get_shared<double>("values", arena);
    CHECK(arena->bytes_used() == 16);
    CHECK(in_arena == viewed);
    // Padding is counted from where the reader's bytes start in the file (origin).
    BinaryWriter later;
    later.bytes() = "abc";
    later.drop_written();
    CHECK(later.position() == 3);
    later.align(8);
    CHECK(later.bytes() == std::string(5, '\0'));
    BinaryReader at_three("\0\0\0\0\0x", 6, "at three", 3);
    at_three.align(8, "x");
    CHECK(at_three.offset() == 5);
    // Padding that is not zeros is refused.
    std::string bad = out.bytes();
    bad[6] = 1;
    BinaryReader damaged(bad.data(), bad.size(), "damaged");
    damaged.get<std::uint8_t>("nine");
    CHECK_THROWS_WITH(damaged.get_shared<double>("values"), Catch::Contains("padding before values is not zeros"));
}
