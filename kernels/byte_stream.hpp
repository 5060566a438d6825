// ByteWriter / ByteReader: the plain byte stream of solver snapshots (state_io.hpp,
// contact_state_io.hpp). Values are stored as their native little-endian bytes
// (doubles bit for bit); an array is its element count (u64) then its elements; a
// tag is 4 ASCII characters that mark a section, so a misaligned or foreign stream
// fails at the first section with its name.
// Both classes offer the same member names (tag, value, values, fixed, sized, count), so one
// visitor template serializes and deserializes a state with the same code:
//   fixed(v, what):  an array whose size the freshly built model already has; the
//                    reader requires the stored count to equal v.size().
//   sized(v, what, max): an array of variable size (candidate lists); the reader
//                    resizes v (count <= max).
//   count(n, what):  a model size (node count...); the reader requires it equal.
// The reader throws StateFormatError naming `what` and the expected and stored values;
// it never reads past the end. ByteWriter owns its buffer; ByteReader borrows its span.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace rw {

static_assert(std::endian::native == std::endian::little, "snapshots are stored little-endian");

class StateFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteWriter {
 public:
  static constexpr bool kReading = false;

  void bytes(const void* p, std::size_t n) {
    if (n == 0) return;  // p may be an empty vector's null data()
    const auto* b = static_cast<const std::byte*>(p);
    buf_.insert(buf_.end(), b, b + n);
  }
  void tag(std::string_view t) { bytes(t.data(), 4); }
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T> && !std::is_class_v<T>, "scalars and enums only");
    if constexpr (std::is_same_v<T, bool>) {
      const std::uint8_t u = v ? 1 : 0;
      bytes(&u, 1);
    } else {
      bytes(&v, sizeof v);
    }
  }
  template <class T, class A>
  void fixed(const std::vector<T, A>& v, std::string_view /*what*/) {
    writeArray(v);
  }
  template <class T, class A>
  void sized(const std::vector<T, A>& v, std::string_view /*what*/, std::size_t /*max*/) {
    writeArray(v);
  }
  template <class T, std::size_t N>
  void values(const std::array<T, N>& a) {
    for (const T& v : a) value(v);
  }
  void count(std::uint64_t n, std::string_view /*what*/) { value(n); }

  const std::vector<std::byte>& data() const { return buf_; }
  std::vector<std::byte> take() { return std::move(buf_); }

 private:
  template <class T, class A>
  void writeArray(const std::vector<T, A>& v) {
    static_assert(std::is_arithmetic_v<T>, "arrays of numbers only");
    value(static_cast<std::uint64_t>(v.size()));
    bytes(v.data(), v.size() * sizeof(T));
  }
  std::vector<std::byte> buf_;
};

class ByteReader {
 public:
  static constexpr bool kReading = true;

  explicit ByteReader(std::span<const std::byte> data) : data_(data) {}

  void bytes(void* p, std::size_t n, std::string_view what) {
    if (n > data_.size() - pos_)
      throw StateFormatError("snapshot ends inside " + std::string(what) + " (" + std::to_string(n) +
                             " bytes wanted at offset " + std::to_string(pos_) + ", " +
                             std::to_string(data_.size() - pos_) + " left)");
    if (n == 0) return;  // p may be an empty vector's null data()
    std::memcpy(p, data_.data() + pos_, n);
    pos_ += n;
  }
  void tag(std::string_view t) {
    char got[4];
    bytes(got, 4, "a section tag");
    if (std::string_view(got, 4) != t.substr(0, 4))
      throw StateFormatError("snapshot section '" + std::string(t.substr(0, 4)) + "' expected at offset " +
                             std::to_string(pos_ - 4) + ", found other bytes (another format or model)");
  }
  template <class T>
  void value(T& v) {
    static_assert(std::is_trivially_copyable_v<T> && !std::is_class_v<T>, "scalars and enums only");
    if constexpr (std::is_same_v<T, bool>) {
      std::uint8_t u = 0;
      bytes(&u, 1, "a flag");
      if (u > 1) throw StateFormatError("snapshot flag at offset " + std::to_string(pos_ - 1) + " is " + std::to_string(u) + ", expected 0 or 1");
      v = u != 0;
    } else {
      bytes(&v, sizeof v, "a value");
    }
  }
  template <class T, std::size_t N>
  void values(std::array<T, N>& a) {
    for (T& v : a) value(v);
  }
  template <class T, class A>
  void fixed(std::vector<T, A>& v, std::string_view what) {
    const std::uint64_t n = readCount(what);
    if (n != v.size())
      throw StateFormatError("snapshot " + std::string(what) + ": " + std::to_string(n) + " values stored, the model has " +
                             std::to_string(v.size()));
    bytes(v.data(), v.size() * sizeof(T), what);
  }
  template <class T, class A>
  void sized(std::vector<T, A>& v, std::string_view what, std::size_t max) {
    const std::uint64_t n = readCount(what);
    if (n > max || n > (data_.size() - pos_) / sizeof(T))
      throw StateFormatError("snapshot " + std::string(what) + ": " + std::to_string(n) + " values stored, at most " +
                             std::to_string(max) + " possible");
    v.resize(static_cast<std::size_t>(n));
    bytes(v.data(), v.size() * sizeof(T), what);
  }
  void count(std::uint64_t expected, std::string_view what) {
    const std::uint64_t n = readCount(what);
    if (n != expected)
      throw StateFormatError("snapshot of another model: " + std::string(what) + " " + std::to_string(n) +
                             ", the model has " + std::to_string(expected));
  }

  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }

 private:
  std::uint64_t readCount(std::string_view what) {
    std::uint64_t n = 0;
    bytes(&n, sizeof n, what);
    return n;
  }
  std::span<const std::byte> data_;
  std::size_t pos_ = 0;
};

}  // namespace rw
