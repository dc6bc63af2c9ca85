#include "output/file_io.hpp"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

namespace myodyn::output {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path) {
    throw std::runtime_error(fmt::format("cannot {} '{}': {}", what, path, std::strerror(errno)));
}

void write_all(int fd, std::string_view bytes, const std::string& path) {
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("write", path);
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view bytes, bool sync) {
    write_file_atomically(path, std::span<const std::string_view>(&bytes, 1), sync);
}

void write_file_atomically(const std::string& path, std::span<const std::string_view> pieces, bool sync) {
    const std::string tmp = path + ".tmp";
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail("create", tmp);
    try {
        for (std::string_view bytes : pieces) write_all(fd, bytes, tmp);
        if (sync && ::fsync(fd) != 0) fail("sync", tmp);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0) fail("close", tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename to", path);
}

std::string read_whole_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(fmt::format("cannot read '{}'", path));
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

AppendFile::~AppendFile() { close(); }

void AppendFile::create(const std::string& path) {
    close();
    path_ = path;
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) fail("create", path);
    size_ = 0;
}

void AppendFile::resume(const std::string& path, std::uint64_t size) {
    close();
    path_ = path;
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ < 0) fail("reopen", path);
    const off_t have = ::lseek(fd_, 0, SEEK_END);
    if (have < 0 || static_cast<std::uint64_t>(have) < size)
        throw std::runtime_error(fmt::format(
            "cannot resume '{}': it holds {} bytes, the checkpoint expects at least {}", path, have, size));
    if (::ftruncate(fd_, static_cast<off_t>(size)) != 0) fail("truncate", path);
    size_ = size;
}

void AppendFile::append(std::string_view block) {
    if (fd_ < 0) return;
    write_all(fd_, block, path_);
    size_ += block.size();
}

void AppendFile::close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

}  // namespace myodyn::output
