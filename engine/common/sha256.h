#pragma once
// SHA-256 (FIPS 180-4) of a byte string, as 64 lower-case hex digits. Used for
// case content hashes and the study-text hash: stable across platforms.
#include <string>
#include <string_view>

#include <array>
#include <cstddef>
#include <cstdint>

namespace studyrun {

/// Incremental SHA-256: Update() any number of times, HexDigest() at the
/// end. Copyable, so a common prefix can be absorbed once and its state
/// reused (the case hashes share their first block).
class Sha256 {
 public:
  Sha256();
  void Update(std::string_view data);
  std::string HexDigest() const;

 private:
  friend std::string Sha256HexScalar(std::string_view data);
  bool scalar_ = false;  // force the portable compression (for tests)
  std::array<uint32_t, 8> h_;
  unsigned char buffer_[64] = {};
  size_t buffered_ = 0;
  uint64_t length_ = 0;
};

std::string Sha256Hex(std::string_view data);

/// The portable implementation alone, and whether Sha256Hex uses the CPU's
/// SHA extensions instead (tests compare the two).
std::string Sha256HexScalar(std::string_view data);
bool Sha256UsesShaNi();

}  // namespace studyrun
