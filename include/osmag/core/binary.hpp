// A flat binary archive for osmag's own files (the prepared planner, `osmag prepare`):
// values in the machine's byte order (the file header records it), vectors as a 32-bit
// count then their elements, strings likewise. The reader checks every count against the
// bytes that are left before allocating, and every index against its bound, so a
// truncated or corrupt file is an ArchiveError, never a crash or an unbounded allocation.
// Checksums are XXH3 (64-bit) from Debian's libxxhash. Arrays a reader may view in place
// (get_shared) are aligned to 8 bytes from the start of the file (align).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "osmag/core/diagnostic.hpp"
#include "osmag/core/shared_array.hpp"

namespace osmag {

/// Asks the kernel to back the 2 MiB-aligned pages inside [data, data + bytes) with huge
/// pages (madvise MADV_HUGEPAGE) before they are first written, when a HugePageAdvice
/// scope on this thread asks for it. For blocks of 4 MiB or more, else nothing. With THP
/// in `madvise` mode (Debian's default) only advised memory gets huge pages.
void advise_huge_pages(const void* data, std::size_t bytes) noexcept;

/// Whether advise_huge_pages advises, on this thread, while the scope lives (scopes
/// nest; off outside any). Off by default because a huge page is a gamble on a virtual
/// machine whose host takes free memory back (free page reporting, as Firecracker's):
/// there the first touch of a 2 MiB page cost 0.05 ms/MB when the host still backed it,
/// 1–2.4 ms/MB when it did not, against a steady 0.37 ms/MB for 4 KiB pages.
class HugePageAdvice {
public:
    explicit HugePageAdvice(bool on) noexcept;
    ~HugePageAdvice();
    HugePageAdvice(const HugePageAdvice&) = delete;
    HugePageAdvice& operator=(const HugePageAdvice&) = delete;
    static bool enabled() noexcept;

private:
    bool previous_;
};

/// `values.reserve(n)`, the new block advised for huge pages (advise_huge_pages): for
/// the large tables a loader fills.
template <class T>
void reserve_huge(std::vector<T>& values, std::size_t n) {
    values.reserve(n);
    advise_huge_pages(values.data(), n * sizeof(T));
}

/// A file that is not what its reader expects: truncated, corrupt, or from elsewhere.
class ArchiveError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// XXH3 64-bit of the bytes. O(n), several GB/s.
std::uint64_t checksum64(const void* data, std::size_t size) noexcept;
/// Of a whole file, read in blocks. Throws ArchiveError when it cannot be read.
std::uint64_t file_checksum(const std::string& path, std::uint64_t* size = nullptr);

/// checksum64 of bytes given in pieces: digest() equals checksum64 of their concatenation.
class StreamingChecksum64 {
public:
    StreamingChecksum64();  ///< throws std::bad_alloc
    ~StreamingChecksum64();
    StreamingChecksum64(const StreamingChecksum64&) = delete;
    StreamingChecksum64& operator=(const StreamingChecksum64&) = delete;
    void update(const void* data, std::size_t size) noexcept;
    std::uint64_t digest() const noexcept;

private:
    void* state_;  ///< XXH3_state_t, kept out of this header
};

/// Appends values to a byte string. Only trivially copyable types go in as raw bytes.
class BinaryWriter {
public:
    template <class T>
    void put(const T& value) {
        static_assert(std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>, "put_bool for bool");
        const auto* p = reinterpret_cast<const char*>(&value);
        bytes_.append(p, sizeof value);
    }
    void put_bool(bool value) { put<std::uint8_t>(value ? 1 : 0); }
    void put_size(std::size_t value) { put<std::uint64_t>(value); }
    /// A count of elements (32 bits: most vectors are short). Throws ArchiveError above
    /// 2³² − 1.
    void put_count(std::size_t count) {
        if (count > 0xffffffffu) throw ArchiveError("more than 2^32 - 1 elements in one vector");
        put<std::uint32_t>(static_cast<std::uint32_t>(count));
    }
    void put_string(std::string_view text) {
        put_count(text.size());
        bytes_.append(text.data(), text.size());
    }
    /// Elements as raw bytes. T must have no padding (so the file's bytes are defined).
    template <class T>
    void put_vector(const std::vector<T>& values) {
        put_array(values.data(), values.size());
    }
    /// `count` elements from `values`, as put_vector writes them.
    template <class T>
    void put_array(const T* values, std::size_t count) {
        static_assert(std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>);
        put_count(count);
        if (count) bytes_.append(reinterpret_cast<const char*>(values), count * sizeof(T));
    }
    /// The same, aligned for BinaryReader::get_shared: the count, then zeros up to a
    /// multiple of 8 bytes from the start of the file (position()), then the elements.
    template <class T>
    void put_shared(const T* values, std::size_t count) {
        static_assert(std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool> && alignof(T) <= 8);
        put_count(count);
        align(8);
        if (count) bytes_.append(reinterpret_cast<const char*>(values), count * sizeof(T));
    }
    template <class T>
    void put_shared(const SharedArray<T>& values) {
        put_shared(values.data(), values.size());
    }
    /// Zeros up to a multiple of `unit` (a power of two) bytes from the start of the file.
    void align(std::size_t unit) { bytes_.append((unit - position() % unit) % unit, '\0'); }
    /// Where the next byte goes, counted from the start of the file (dropped bytes too).
    std::size_t position() const noexcept { return dropped_ + bytes_.size(); }
    /// Empties the buffer once its bytes are in the file; position() goes on counting.
    void drop_written() {
        dropped_ += bytes_.size();
        bytes_.clear();
    }
    void put_bools(const std::vector<bool>& values);
    void put_strings(const std::vector<std::string>& values);
    void put_diagnostics(const Diagnostics& diagnostics);
    /// Opens a section: its four-letter tag and its length in bytes (end_section writes
    /// it), so that a reader can take each section apart (BinaryReader::section).
    std::size_t begin_section(const char (&tag)[5]) {
        bytes_.append(tag, 4);
        put<std::uint64_t>(0);
        return bytes_.size();
    }
    void end_section(std::size_t opened) {
        const std::uint64_t length = bytes_.size() - opened;
        std::memcpy(&bytes_[opened - 8], &length, sizeof length);
    }

    const std::string& bytes() const noexcept { return bytes_; }
    std::string& bytes() noexcept { return bytes_; }

private:
    std::string bytes_;
    std::size_t dropped_ = 0;  ///< bytes emptied by drop_written()
};

/// Reads what BinaryWriter wrote from a byte range it does not own. Every get checks the
/// bytes left and throws ArchiveError("<context>: truncated at byte N reading …") when they
/// are too few. `origin`: where `data` starts in the file (alignment is counted from the
/// file's start). `keeper`, when given, keeps the bytes alive: get_shared then views them
/// in place instead of copying (the bytes must not change while anything views them).
class BinaryReader {
public:
    BinaryReader(const char* data, std::size_t size, std::string context, std::size_t origin = 0,
                 std::shared_ptr<const void> keeper = nullptr)
        : data_(data), size_(size), origin_(origin), context_(std::move(context)), keeper_(std::move(keeper)) {}

    template <class T>
    T get(const char* what) {
        static_assert(std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>);
        need(sizeof(T), what);
        T value;
        std::memcpy(&value, data_ + offset_, sizeof value);
        offset_ += sizeof value;
        return value;
    }
    bool get_bool(const char* what);
    /// A count of elements of `element_size` bytes each, refused when they cannot all be
    /// in the rest of the file.
    std::size_t get_count(const char* what, std::size_t element_size = 1);
    std::string get_string(const char* what);
    template <class T>
    std::vector<T> get_vector(const char* what) {
        static_assert(std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>);
        const std::size_t n = get_count(what, sizeof(T));
        std::vector<T> values;
        reserve_huge(values, n);
        values.resize(n);
        if (n) std::memcpy(values.data(), data_ + offset_, n * sizeof(T));
        offset_ += n * sizeof(T);
        return values;
    }
    /// The same into `values`, whose memory is reused when it is large enough (a
    /// reader's scratch arrays).
    template <class T>
    void get_vector(const char* what, std::vector<T>& values) {
        static_assert(std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>);
        const std::size_t n = get_count(what, sizeof(T));
        values.resize(n);
        if (n) std::memcpy(values.data(), data_ + offset_, n * sizeof(T));
        offset_ += n * sizeof(T);
    }
    /// What put_shared wrote: a view of the bytes in place when a keeper keeps them and
    /// they are aligned for T in memory, else a copy (into `arena` when given: many small
    /// arrays in a few chunks). O(1) or O(n).
    template <class T>
    SharedArray<T> get_shared(const char* what, const std::shared_ptr<MonotonicArena>& arena = nullptr) {
        static_assert(std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool> && alignof(T) <= 8);
        const std::size_t n = get_count(what, sizeof(T));
        align(8, what);
        const char* at = get_bytes(n * sizeof(T), what);
        if (viewable(at, alignof(T))) return SharedArray<T>(ArrayView<T>(reinterpret_cast<const T*>(at), n), keeper_);
        if (n == 0) return {};
        if (arena) {
            void* copy = arena->allocate(n * sizeof(T));
            std::memcpy(copy, at, n * sizeof(T));
            return SharedArray<T>(ArrayView<T>(static_cast<const T*>(copy), n), arena);
        }
        std::vector<T> values(n);
        std::memcpy(values.data(), at, n * sizeof(T));
        return SharedArray<T>(std::move(values));
    }
    /// Skips the zeros BinaryWriter::align wrote (ArchiveError when they are not zeros).
    void align(std::size_t unit, const char* what);
    /// The next `bytes` bytes, in place; moves past them.
    const char* get_bytes(std::size_t bytes, const char* what) {
        need(bytes, what);
        const char* at = data_ + offset_;
        offset_ += bytes;
        return at;
    }
    /// Whether bytes at `at` (of this reader) may be viewed in place as a type of
    /// `alignment`: a keeper keeps them and they are aligned in memory.
    bool viewable(const char* at, std::size_t alignment) const noexcept {
        return keeper_ && reinterpret_cast<std::uintptr_t>(at) % alignment == 0;
    }
    /// What keeps the bytes alive, or null (the caller's bytes: copy what is kept).
    const std::shared_ptr<const void>& keeper() const noexcept { return keeper_; }
    std::vector<bool> get_bools(const char* what);
    std::vector<std::string> get_strings(const char* what);
    Diagnostics get_diagnostics(const char* what);
    /// An index below `bound` (or equal to `none` when `none_allowed`).
    std::uint32_t get_index(std::uint32_t bound, const char* what, bool none_allowed = false);
    /// An enum stored as its underlying integer, at most `last`.
    template <class E>
    E get_enum(E last, const char* what) {
        const auto raw = get<std::uint8_t>(what);
        if (raw > static_cast<std::uint8_t>(last)) fail(std::string("bad ") + what);
        return static_cast<E>(raw);
    }
    /// The next section, which must have `tag`: a reader over its bytes alone (named
    /// "<context> section TAG" in errors); this one moves past it.
    BinaryReader section(const char (&tag)[5]);
    /// The same, named "<context> section TAG <name>" (one of many sections of a tag).
    BinaryReader section(const char (&tag)[5], std::string_view name);
    /// Fails unless every byte was read.
    void expect_end() const {
        if (!at_end()) fail("unread bytes at the end of the section");
    }
    /// Metres from the origin no local coordinate exceeds: a map's frame spans at most the
    /// Earth (40,000 km round).
    static constexpr double max_coordinate = 4e7;
    /// Checks that x and y are finite and within max_coordinate.
    void check_point(double x, double y, const char* what) const {
        if (!(std::abs(x) <= max_coordinate && std::abs(y) <= max_coordinate))
            fail(std::string(what) + ": a coordinate out of range");
    }
    /// check_point for every point (a range of types with x and y).
    template <class Points>
    void check_points(const Points& points, const char* what) const {
        for (const auto& p : points) check_point(p.x, p.y, what);
    }
    /// Checks that `value` is a cost: at least 0 (+infinity allowed), not NaN.
    void check_cost(double value, const char* what) const {
        if (!(value >= 0.0)) fail(std::string(what) + ": not a cost");
    }
    /// Checks that every value of `indices` is below `bound`.
    void check_indices(const std::vector<std::uint32_t>& indices, std::uint32_t bound, const char* what,
                       bool none_allowed = false) const;

    [[noreturn]] void fail(const std::string& what) const;
    std::size_t offset() const noexcept { return offset_; }
    const char* data() const noexcept { return data_; }
    std::size_t size() const noexcept { return size_; }
    bool at_end() const noexcept { return offset_ == size_; }

private:
    void need(std::size_t bytes, const char* what) const;

    const char* data_;
    std::size_t size_;
    std::size_t origin_;
    std::size_t offset_ = 0;
    std::string context_;
    std::shared_ptr<const void> keeper_;
};

}  // namespace osmag
