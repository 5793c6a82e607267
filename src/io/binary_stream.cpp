#include "io/binary_stream.h"

#include <fmt/format.h>

#include <bit>

#include "particles/state_digest.h"

namespace sph {

void BinaryWriter::f64(double v) {
  u64(std::bit_cast<std::uint64_t>(v));
}

void BinaryWriter::str(std::string_view s) {
  u64(s.size());
  bytes_.append(s);
}

void BinaryWriter::strings(const std::vector<std::string>& v) {
  u64(v.size());
  for (const auto& s : v) str(s);
}

void BinaryWriter::f64s(const std::vector<double>& v) {
  u64(v.size());
  for (double d : v) f64(d);
}

void BinaryWriter::vectors(const VectorField& v) {
  u32(static_cast<std::uint32_t>(v.dimension()));
  u64(v.size());
  v.forEachComponent([this](const std::vector<double>& c) {
    for (double x : c) f64(x);
  });
}

void BinaryWriter::i64s(const std::vector<std::int64_t>& v) {
  u64(v.size());
  for (std::int64_t i : v) i64(i);
}

void BinaryWriter::i32s(const std::vector<int>& v) {
  u64(v.size());
  for (int i : v) u32(static_cast<std::uint32_t>(i));
}

void BinaryWriter::u32s(const std::vector<std::uint32_t>& v) {
  u64(v.size());
  for (std::uint32_t i : v) u32(i);
}

void BinaryReader::need(size_t n) const {
  if (n > left()) {
    throw BinaryFormatError(
        fmt::format("it ends after {} bytes where {} more were expected", bytes_.size(), n));
  }
}

std::uint8_t BinaryReader::u8() {
  need(1);
  return static_cast<std::uint8_t>(bytes_[at_++]);
}

double BinaryReader::f64() {
  return std::bit_cast<double>(u64());
}

bool BinaryReader::boolean() {
  const std::uint8_t v = u8();
  if (v > 1) throw BinaryFormatError(fmt::format("a flag holds {}, not 0 or 1", v));
  return v == 1;
}

size_t BinaryReader::count(size_t itemBytes) {
  const std::uint64_t n = u64();
  if (itemBytes > 0 && n > left() / itemBytes) {
    throw BinaryFormatError(
        fmt::format("a length of {} items does not fit in the {} bytes that are left", n, left()));
  }
  return static_cast<size_t>(n);
}

std::string BinaryReader::str() {
  const size_t n = count(1);
  std::string s(bytes_.substr(at_, n));
  at_ += n;
  return s;
}

Vec3 BinaryReader::vec3() {
  Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = f64();
  return v;
}

std::vector<std::string> BinaryReader::strings() {
  std::vector<std::string> v(count(8));
  for (auto& s : v) s = str();
  return v;
}

std::vector<double> BinaryReader::f64s() {
  std::vector<double> v(count(8));
  for (double& d : v) d = f64();
  return v;
}

VectorField BinaryReader::vectors() {
  const std::uint32_t dimension = u32();
  if (dimension != 2 && dimension != 3) {
    throw BinaryFormatError(fmt::format("a vector field has dimension {}", dimension));
  }
  VectorField v(static_cast<int>(dimension));
  v.resize(count(8 * dimension));
  v.forEachComponent([this](std::vector<double>& c) {
    for (double& x : c) x = f64();
  });
  return v;
}

std::vector<std::int64_t> BinaryReader::i64s() {
  std::vector<std::int64_t> v(count(8));
  for (std::int64_t& i : v) i = i64();
  return v;
}

std::vector<int> BinaryReader::i32s() {
  std::vector<int> v(count(4));
  for (int& i : v) i = static_cast<int>(u32());
  return v;
}

std::vector<std::uint32_t> BinaryReader::u32s() {
  std::vector<std::uint32_t> v(count(4));
  for (std::uint32_t& i : v) i = u32();
  return v;
}

std::uint64_t byteChecksum(std::string_view bytes) {
  DigestMixer m;
  m.add(static_cast<std::uint64_t>(bytes.size()));
  for (size_t at = 0; at < bytes.size(); at += 8) {
    std::uint64_t w = 0;
    for (size_t k = 0; k < 8 && at + k < bytes.size(); ++k)
      w |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + k])) << (8 * k);
    m.add(w);
  }
  return m.value();
}

}  // namespace sph
