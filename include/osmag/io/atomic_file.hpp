// A file written in pieces and put in place atomically: what write_text_file_atomically
// does for one string, for output too big to hold whole (a prepared planner).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "osmag/io/writer.hpp"

namespace osmag::io {

/// A temporary file in the target's folder (mkstemp). commit() fsyncs it and renames it
/// onto the path (with overwrite) or hard-links it there (without, so that a file that
/// appeared meanwhile is not replaced either); an existing file keeps its permissions, a
/// new one gets 0666 & ~umask. Destroyed without commit(), the temporary file is removed
/// and `path` is left untouched. Every failure throws WriteError ("<path> exists; use
/// -O/--overwrite to replace it", folder missing or not writable, disk full).
class AtomicFile {
public:
    /// Throws WriteError at once when `path` exists and !options.overwrite, or is a folder.
    AtomicFile(std::string path, const WriteOptions& options);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// Appends. O(bytes).
    void write(std::string_view bytes);
    /// Overwrites bytes already written, at `offset` (a header filled in at the end).
    /// Precondition: offset + bytes.size() <= size().
    void write_at(std::uint64_t offset, std::string_view bytes);
    std::uint64_t size() const noexcept { return size_; }
    /// Puts the file in place. Call once; nothing may be written after it.
    void commit();

private:
    void put(std::uint64_t offset, std::string_view bytes);  ///< all of it, retrying short writes
    [[noreturn]] void fail(int error) const;

    std::string path_;
    std::string temporary_;  ///< empty once renamed or linked away
    int fd_ = -1;
    bool overwrite_ = false;
    bool existed_ = false;
    unsigned existing_mode_ = 0;
    std::uint64_t size_ = 0;
};

}  // namespace osmag::io
