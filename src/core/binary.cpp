#include "osmag/core/binary.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <fstream>
#include <new>

#include <xxhash.h>

namespace osmag {

namespace {
thread_local bool huge_page_advice = false;
}  // namespace

HugePageAdvice::HugePageAdvice(bool on) noexcept : previous_(huge_page_advice) { huge_page_advice = on; }
HugePageAdvice::~HugePageAdvice() { huge_page_advice = previous_; }
bool HugePageAdvice::enabled() noexcept { return huge_page_advice; }

void advise_huge_pages(const void* data, std::size_t bytes) noexcept {
#ifdef MADV_HUGEPAGE
    constexpr std::uintptr_t huge = std::uintptr_t{1} << 21;
    if (!huge_page_advice || !data || bytes < 2 * huge) return;
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1), last = (begin + bytes) & ~(huge - 1);
    // Advice only: where the kernel has no huge pages, or THP is off, nothing changes.
    if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
    (void)data, (void)bytes;
#endif
}

std::uint64_t checksum64(const void* data, std::size_t size) noexcept { return XXH3_64bits(data, size); }

StreamingChecksum64::StreamingChecksum64() : state_(XXH3_createState()) {
    if (!state_) throw std::bad_alloc();
    XXH3_64bits_reset(static_cast<XXH3_state_t*>(state_));
}

StreamingChecksum64::~StreamingChecksum64() { XXH3_freeState(static_cast<XXH3_state_t*>(state_)); }

void StreamingChecksum64::update(const void* data, std::size_t size) noexcept {
    XXH3_64bits_update(static_cast<XXH3_state_t*>(state_), data, size);
}

std::uint64_t StreamingChecksum64::digest() const noexcept {
    return XXH3_64bits_digest(static_cast<const XXH3_state_t*>(state_));
}

std::uint64_t file_checksum(const std::string& path, std::uint64_t* size) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ArchiveError(path + ": cannot be read");
    StreamingChecksum64 checksum;
    std::vector<char> block(1 << 20);
    std::uint64_t total = 0;
    while (in) {
        in.read(block.data(), static_cast<std::streamsize>(block.size()));
        const auto got = static_cast<std::size_t>(in.gcount());
        checksum.update(block.data(), got);
        total += got;
    }
    if (in.bad()) throw ArchiveError(path + ": read error");
    if (size) *size = total;
    return checksum.digest();
}

// --- Writer ---------------------------------------------------------------------------------

void BinaryWriter::put_bools(const std::vector<bool>& values) {
    put_count(values.size());
    for (bool v : values) put_bool(v);
}

void BinaryWriter::put_strings(const std::vector<std::string>& values) {
    put_count(values.size());
    for (const auto& v : values) put_string(v);
}

void BinaryWriter::put_diagnostics(const Diagnostics& diagnostics) {
    put_count(diagnostics.size());
    for (const auto& d : diagnostics) {
        put_string(d.code);
        put<std::uint8_t>(static_cast<std::uint8_t>(d.severity));
        put_string(d.message);
        put_strings(d.elements);
        put_string(d.file);
        put<std::int32_t>(d.line);
        put_bool(d.location.has_value());
        if (d.location) {
            put(d.location->x), put(d.location->y);
            put_string(d.location->level);
        }
        put_count(d.values.size());
        for (const auto& [name, value] : d.values) put_string(name), put(value);
        put_count(d.shapes.size());
        for (const auto& shape : d.shapes) {
            put<std::uint8_t>(static_cast<std::uint8_t>(shape.kind));
            put_count(shape.rings.size());
            for (const auto& ring : shape.rings) put_vector(ring);
        }
    }
}

// --- Reader ---------------------------------------------------------------------------------

void BinaryReader::fail(const std::string& what) const {
    throw ArchiveError(context_ + ": corrupt at byte " + std::to_string(offset_) + ": " + what);
}

void BinaryReader::need(std::size_t bytes, const char* what) const {
    if (bytes > size_ - offset_)
        throw ArchiveError(context_ + ": truncated at byte " + std::to_string(offset_) + " reading " + what);
}

bool BinaryReader::get_bool(const char* what) {
    const auto v = get<std::uint8_t>(what);
    if (v > 1) fail(std::string("bad flag ") + what);
    return v == 1;
}

std::size_t BinaryReader::get_count(const char* what, std::size_t element_size) {
    const auto n = get<std::uint32_t>(what);
    // Every element takes at least a byte (or element_size): more than the bytes left
    // cannot be real, and refusing here bounds what a corrupt count can allocate.
    const std::size_t left = size_ - offset_;
    if (n > left / (element_size ? element_size : 1)) need(left + 1, what);
    return static_cast<std::size_t>(n);
}

std::string BinaryReader::get_string(const char* what) {
    const std::size_t n = get_count(what);
    std::string text(data_ + offset_, n);
    offset_ += n;
    return text;
}

std::vector<bool> BinaryReader::get_bools(const char* what) {
    std::vector<bool> values(get_count(what));
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = get_bool(what);
    return values;
}

std::vector<std::string> BinaryReader::get_strings(const char* what) {
    std::vector<std::string> values(get_count(what, 4));
    for (auto& v : values) v = get_string(what);
    return values;
}

Diagnostics BinaryReader::get_diagnostics(const char* what) {
    Diagnostics out;
    const std::size_t n = get_count(what, 4);
    for (std::size_t k = 0; k < n; ++k) {
        Diagnostic d;
        d.code = get_string(what);
        d.severity = get_enum(Severity::error, what);
        d.message = get_string(what);
        d.elements = get_strings(what);
        d.file = get_string(what);
        d.line = get<std::int32_t>(what);
        if (get_bool(what)) {
            Location l;
            l.x = get<double>(what), l.y = get<double>(what);
            l.level = get_string(what);
            d.location = std::move(l);
        }
        d.values.resize(get_count(what, 12));
        for (auto& [name, value] : d.values) name = get_string(what), value = get<double>(what);
        d.shapes.resize(get_count(what, 5));
        for (auto& shape : d.shapes) {
            shape.kind = get_enum(Shape::Kind::polygon, what);
            shape.rings.resize(get_count(what, 4));
            for (auto& ring : shape.rings) ring = get_vector<std::array<double, 2>>(what);
        }
        out.add(std::move(d));
    }
    return out;
}

std::uint32_t BinaryReader::get_index(std::uint32_t bound, const char* what, bool none_allowed) {
    const auto v = get<std::uint32_t>(what);
    if (v >= bound && !(none_allowed && v == 0xffffffffu))
        fail(std::string(what) + " " + std::to_string(v) + " out of range (" + std::to_string(bound) + ")");
    return v;
}

void BinaryReader::check_indices(const std::vector<std::uint32_t>& indices, std::uint32_t bound, const char* what,
                                 bool none_allowed) const {
    for (const auto v : indices)
        if (v >= bound && !(none_allowed && v == 0xffffffffu))
            fail(std::string(what) + " " + std::to_string(v) + " out of range (" + std::to_string(bound) + ")");
}

void BinaryReader::align(std::size_t unit, const char* what) {
    const std::size_t pad = (unit - (origin_ + offset_) % unit) % unit;
    const char* at = get_bytes(pad, what);
    for (std::size_t k = 0; k < pad; ++k)
        if (at[k] != 0) fail(std::string("padding before ") + what + " is not zeros");
}

BinaryReader BinaryReader::section(const char (&tag)[5]) { return section(tag, {}); }

BinaryReader BinaryReader::section(const char (&tag)[5], std::string_view name) {
    need(12, tag);
    if (std::memcmp(data_ + offset_, tag, 4) != 0) fail(std::string("expected section ") + tag);
    offset_ += 4;
    const auto length = get<std::uint64_t>(tag);
    need(length, tag);
    std::string context = context_ + " section " + tag;
    if (!name.empty()) context.append(" ").append(name);
    BinaryReader inner(data_ + offset_, static_cast<std::size_t>(length), std::move(context), origin_ + offset_,
                       keeper_);
    offset_ += static_cast<std::size_t>(length);
    return inner;
}

}  // namespace osmag
