// Robust file writing for the output layer: whole files are written to a temporary name and
// renamed (a killed run never leaves a half-written file under the real name); histories are
// appended one complete block per output time; a small byte codec for the checkpoint.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace myodyn::output {

// Writes `bytes` to `path` through `path + ".tmp"` and a rename. With `sync`, the data reach
// the disk before the rename (used for checkpoints).
void write_file_atomically(const std::string& path, std::string_view bytes, bool sync = false);
// The same for a file given as consecutive pieces (written in order, never joined in memory).
void write_file_atomically(const std::string& path, std::span<const std::string_view> pieces, bool sync = false);

// Reads a whole file; throws std::runtime_error naming the path when it cannot.
std::string read_whole_file(const std::string& path);

// An append-only file written in whole blocks: each append() is one write(2) of a complete
// block (all rows of one output time), so a killed process leaves the file ending at a block
// boundary. (Linux may cut a write at a page boundary only when the kill lands inside it.)
class AppendFile {
public:
    AppendFile() = default;
    AppendFile(const AppendFile&) = delete;
    AppendFile& operator=(const AppendFile&) = delete;
    ~AppendFile();

    // Creates or empties the file.
    void create(const std::string& path);
    // Reopens a file of a run being resumed, cut back to `size` bytes (what it held when the
    // checkpoint was written); later blocks are appended after it.
    void resume(const std::string& path, std::uint64_t size);
    void append(std::string_view block);
    void close();
    bool is_open() const { return fd_ >= 0; }
    std::uint64_t size() const { return size_; }
    const std::string& path() const { return path_; }

private:
    int fd_ = -1;
    std::uint64_t size_ = 0;
    std::string path_;
};

// Little-endian binary encoding of plain values and arrays (the checkpoint's payload).
class ByteWriter {
public:
    template <class T>
    void put(const T& v) {
        static_assert(std::is_arithmetic_v<T>);
        const auto* p = reinterpret_cast<const char*>(&v);
        bytes_.append(p, sizeof(T));
    }
    template <class T>
    void put_vector(const std::vector<T>& v) {
        static_assert(std::is_arithmetic_v<T>);
        put<std::uint64_t>(v.size());
        bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    void put_string(std::string_view s) {
        put<std::uint64_t>(s.size());
        bytes_.append(s);
    }
    const std::string& bytes() const { return bytes_; }
    std::string take() { return std::move(bytes_); }

private:
    std::string bytes_;
};

// Reads what ByteWriter wrote; throws std::runtime_error("truncated ...") past the end.
class ByteReader {
public:
    explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}
    template <class T>
    T get() {
        static_assert(std::is_arithmetic_v<T>);
        T v{};
        std::memcpy(&v, take(sizeof(T)), sizeof(T));
        return v;
    }
    template <class T>
    std::vector<T> get_vector() {
        static_assert(std::is_arithmetic_v<T>);
        const auto n = get<std::uint64_t>();
        if (n > (bytes_.size() - pos_) / sizeof(T)) throw std::runtime_error("truncated data");
        std::vector<T> v(n);
        if (n > 0) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
        return v;
    }
    std::string get_string() {
        const auto n = get<std::uint64_t>();
        if (n > bytes_.size() - pos_) throw std::runtime_error("truncated data");
        return std::string(take(n), n);
    }
    std::size_t remaining() const { return bytes_.size() - pos_; }

private:
    const char* take(std::size_t n) {
        if (n > bytes_.size() - pos_) throw std::runtime_error("truncated data");
        const char* p = bytes_.data() + pos_;
        pos_ += n;
        return p;
    }
    std::string_view bytes_;
    std::size_t pos_ = 0;
};

// 64-bit FNV-1a, for fingerprints and checksums (not cryptographic).
class Fnv1a {
public:
    void add(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) {
            h_ ^= p[i];
            h_ *= 1099511628211ULL;
        }
    }
    template <class T>
    void add(const T& v) {
        static_assert(std::is_arithmetic_v<T>);
        add(&v, sizeof(T));
    }
    template <class T>
    void add_vector(const std::vector<T>& v) {
        add<std::uint64_t>(v.size());
        add(v.data(), v.size() * sizeof(T));
    }
    std::uint64_t value() const { return h_; }

private:
    std::uint64_t h_ = 14695981039346656037ULL;
};

}  // namespace myodyn::output
