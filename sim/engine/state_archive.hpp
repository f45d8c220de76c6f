// A bit-exact binary archive of simulation state, for checkpoints. One function per type,
// io(StateArchive&, T&), both writes and reads (the archive knows which it does), so each type's
// member list is written once and a reader can never disagree with its writer. Numbers are stored
// fixed-width little-endian: doubles as their 64 raw bits, integers as 64-bit two's complement,
// bools as one byte, so a restored state is the saved one to the last bit on any machine.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pushbelt {

// A read past the end of the bytes, or a length that cannot be (a damaged file).
class ArchiveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateArchive {
 public:
  // An archive that appends to its bytes.
  static StateArchive writer() { return StateArchive(); }
  // An archive that reads `bytes` (which must outlive it).
  static StateArchive reader(std::string_view bytes) {
    StateArchive a;
    a.reading_ = true;
    a.in_ = bytes;
    return a;
  }
  bool reading() const { return reading_; }
  const std::string& bytes() const { return out_; }
  bool at_end() const { return pos_ == in_.size(); }

  // The raw words every other type is made of.
  void word(std::uint64_t& v) {
    if (reading_) {
      if (in_.size() - pos_ < 8) throw ArchiveError("the state ends early (byte " + std::to_string(pos_) + ")");
      v = 0;
      for (int i = 0; i < 8; ++i) v |= std::uint64_t(static_cast<unsigned char>(in_[pos_ + i])) << (8 * i);
      pos_ += 8;
    } else {
      for (int i = 0; i < 8; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
    }
  }
  void byte(unsigned char& v) {
    if (reading_) {
      if (pos_ >= in_.size()) throw ArchiveError("the state ends early (byte " + std::to_string(pos_) + ")");
      v = static_cast<unsigned char>(in_[pos_++]);
    } else {
      out_.push_back(static_cast<char>(v));
    }
  }
  // A count of `min_bytes`-sized items: on reading, a count the rest of the bytes cannot hold is
  // refused before anything is allocated for it.
  std::size_t count(std::size_t n, std::size_t min_bytes) {
    std::uint64_t v = n;
    word(v);
    if (reading_ && (min_bytes == 0 ? v > (1u << 30) : v > (in_.size() - pos_) / min_bytes)) {
      throw ArchiveError("a length of " + std::to_string(v) + " items does not fit the rest of the state");
    }
    return std::size_t(v);
  }

 private:
  StateArchive() = default;
  bool reading_ = false;
  std::string out_;
  std::string_view in_;
  std::size_t pos_ = 0;
};

inline void io(StateArchive& a, double& x) {
  std::uint64_t bits;
  static_assert(sizeof bits == sizeof x);
  __builtin_memcpy(&bits, &x, sizeof bits);
  a.word(bits);
  __builtin_memcpy(&x, &bits, sizeof bits);
}
inline void io(StateArchive& a, long long& x) {
  std::uint64_t v = static_cast<std::uint64_t>(x);
  a.word(v);
  x = static_cast<long long>(v);
}
inline void io(StateArchive& a, long& x) {
  long long v = x;
  io(a, v);
  x = long(v);
}
inline void io(StateArchive& a, int& x) {
  long long v = x;
  io(a, v);
  x = int(v);
}
inline void io(StateArchive& a, bool& x) {
  unsigned char v = x ? 1 : 0;
  a.byte(v);
  x = v != 0;
}
inline void io(StateArchive& a, char& x) {
  unsigned char v = static_cast<unsigned char>(x);
  a.byte(v);
  x = static_cast<char>(v);
}
inline void io(StateArchive& a, std::string& s) {
  const std::size_t n = a.count(s.size(), 1);
  if (a.reading()) s.resize(n);
  for (char& c : s) {
    unsigned char v = static_cast<unsigned char>(c);
    a.byte(v);
    c = static_cast<char>(v);
  }
}
// Fixed-size Eigen vectors and matrices: their coefficients in storage order.
template <class S, int R, int C, int O, int MR, int MC>
void io(StateArchive& a, Eigen::Matrix<S, R, C, O, MR, MC>& m) {
  static_assert(R > 0 && C > 0, "only fixed-size matrices");
  for (int i = 0; i < R * C; ++i) io(a, m.data()[i]);
}
inline void io(StateArchive& a, Eigen::Quaterniond& q) {
  for (int i = 0; i < 4; ++i) io(a, q.coeffs()[i]);
}
template <class T, std::size_t N>
void io(StateArchive& a, std::array<T, N>& v) {
  for (T& e : v) io(a, e);
}
template <class T>
void io(StateArchive& a, std::vector<T>& v) {
  const std::size_t n = a.count(v.size(), 1);
  if (a.reading()) v.resize(n);
  for (T& e : v) io(a, e);
}
// Several members in one line: io_all(a, s.x, s.y, s.z).
template <class... T>
void io_all(StateArchive& a, T&... x) {
  (io(a, x), ...);
}

// FNV-1a, 64 bits: the checksum of a checkpoint's payload and the hash of its scenario.
inline std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace pushbelt
