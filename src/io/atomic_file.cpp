#include "osmag/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace osmag::io {

namespace {

std::string folder_of(const std::string& path) {
    const std::filesystem::path target(path);
    return target.has_parent_path() ? target.parent_path().string() : std::string(".");
}

}  // namespace

AtomicFile::AtomicFile(std::string path, const WriteOptions& options)
    : path_(std::move(path)), overwrite_(options.overwrite) {
    if (path_.empty()) throw WriteError("cannot write: no file name given");
    struct stat existing;
    existed_ = ::stat(path_.c_str(), &existing) == 0;
    if (existed_ && !overwrite_) throw WriteError(path_ + " exists; use -O/--overwrite to replace it");
    if (existed_ && S_ISDIR(existing.st_mode)) throw WriteError("cannot write " + path_ + ": it is a folder");
    existing_mode_ = existed_ ? existing.st_mode & 07777 : 0;
    const std::string folder = folder_of(path_);
    const std::string name = "." + std::filesystem::path(path_).filename().string() + ".tmp-XXXXXX";
    temporary_ = (std::filesystem::path(folder) / name).string();
    fd_ = ::mkstemp(temporary_.data());
    if (fd_ < 0) {
        const int error = errno;
        temporary_.clear();
        throw WriteError("cannot write " + path_ + ": cannot create a file in " + folder + ": " + std::strerror(error));
    }
}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

void AtomicFile::fail(int error) const { throw WriteError("cannot write " + path_ + ": " + std::strerror(error)); }

void AtomicFile::write(std::string_view bytes) {
    put(size_, bytes);
    size_ += bytes.size();
}

void AtomicFile::write_at(std::uint64_t offset, std::string_view bytes) { put(offset, bytes); }

void AtomicFile::put(std::uint64_t offset, std::string_view bytes) {
    const char* data = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t written = ::pwrite(fd_, data, left, static_cast<off_t>(offset));
        if (written < 0) {
            if (errno == EINTR) continue;
            fail(errno);
        }
        data += written, offset += static_cast<std::uint64_t>(written);
        left -= static_cast<std::size_t>(written);
    }
}

void AtomicFile::commit() {
    mode_t mode = static_cast<mode_t>(existing_mode_);
    if (!existed_) {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    if (::fchmod(fd_, mode) != 0 || ::fsync(fd_) != 0) fail(errno);
    const int closed = ::close(fd_);
    fd_ = -1;
    if (closed != 0) fail(errno);
    if (overwrite_) {
        if (::rename(temporary_.c_str(), path_.c_str()) != 0) fail(errno);
        temporary_.clear();
    } else if (::link(temporary_.c_str(), path_.c_str()) == 0) {
        // Never replaces a file that appeared meanwhile: link(2) fails if `path` exists.
        // The destructor removes the temporary name.
    } else if (errno == EPERM || errno == EOPNOTSUPP || errno == ENOSYS) {
        // A file system without hard links: check again, then rename.
        if (::access(path_.c_str(), F_OK) == 0) throw WriteError(path_ + " exists; use -O/--overwrite to replace it");
        if (::rename(temporary_.c_str(), path_.c_str()) != 0) fail(errno);
        temporary_.clear();
    } else {
        const int error = errno;
        if (error == EEXIST) throw WriteError(path_ + " exists; use -O/--overwrite to replace it");
        fail(error);
    }
    const int directory = ::open(folder_of(path_).c_str(), O_RDONLY | O_DIRECTORY);
    if (directory >= 0) {
        ::fsync(directory);  // best effort: makes the new name durable
        ::close(directory);
    }
}

}  // namespace osmag::io
