#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "particles/particles.h"

namespace sph {

// Little-endian binary encoding for restart files: fixed-width integers, IEEE doubles bit for
// bit, strings and arrays with a 64-bit length in front.
class BinaryWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) { raw(v); }
  void u64(std::uint64_t v) { raw(v); }
  void i64(std::int64_t v) { raw(static_cast<std::uint64_t>(v)); }
  void f64(double v);
  void boolean(bool v) { u8(v ? 1 : 0); }
  void str(std::string_view s);
  void vec3(const Vec3& v) { f64(v[0]), f64(v[1]), f64(v[2]); }
  void strings(const std::vector<std::string>& v);
  void f64s(const std::vector<double>& v);
  // Its dimension, its length, then each component array.
  void vectors(const VectorField& v);
  void i64s(const std::vector<std::int64_t>& v);
  void i32s(const std::vector<int>& v);
  void u32s(const std::vector<std::uint32_t>& v);

  // Bytes another writer encoded, as they are.
  void append(std::string_view encoded) { bytes_.append(encoded); }

  const std::string& bytes() const { return bytes_; }

 private:
  template <class T>
  void raw(T v) {
    for (size_t k = 0; k < sizeof(T); ++k)
      bytes_.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
  }
  std::string bytes_;
};

// A read past the end or a length that cannot be right: the file is truncated or corrupt.
class BinaryFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads what BinaryWriter wrote. Every read checks the bytes left, and every length is
// checked against them before anything is allocated, so a damaged file throws
// BinaryFormatError instead of reading out of bounds or asking for terabytes.
class BinaryReader {
 public:
  explicit BinaryReader(std::string_view bytes) : bytes_(bytes) {}

  std::uint8_t u8();
  std::uint32_t u32() { return raw<std::uint32_t>(); }
  std::uint64_t u64() { return raw<std::uint64_t>(); }
  std::int64_t i64() { return static_cast<std::int64_t>(raw<std::uint64_t>()); }
  double f64();
  bool boolean();
  std::string str();
  Vec3 vec3();
  std::vector<std::string> strings();
  std::vector<double> f64s();
  VectorField vectors();
  std::vector<std::int64_t> i64s();
  std::vector<int> i32s();
  std::vector<std::uint32_t> u32s();
  // A count of items of at least `itemBytes` bytes each that the rest of the input can hold.
  size_t count(size_t itemBytes);

  size_t left() const { return bytes_.size() - at_; }
  bool atEnd() const { return at_ == bytes_.size(); }

 private:
  void need(size_t n) const;
  template <class T>
  T raw() {
    need(sizeof(T));
    T v = 0;
    for (size_t k = 0; k < sizeof(T); ++k)
      v |= static_cast<T>(static_cast<unsigned char>(bytes_[at_ + k])) << (8 * k);
    at_ += sizeof(T);
    return v;
  }
  std::string_view bytes_;
  size_t at_ = 0;
};

// A 64-bit checksum of bytes (the DigestMixer over 8-byte little-endian words, the last one
// zero-padded, and the length).
std::uint64_t byteChecksum(std::string_view bytes);

}  // namespace sph
