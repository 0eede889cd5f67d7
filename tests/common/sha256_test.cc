// SHA-256 (FIPS 180-4) against the standard's test vectors.
#include "engine/common/sha256.h"

#include <gtest/gtest.h>

namespace studyrun {
namespace {

TEST(Sha256, MatchesTheFipsTestVectors) {
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

}  // namespace
}  // namespace studyrun

namespace studyrun {
namespace {

TEST(Sha256, TheCpuExtensionsAndThePortableCodeAgreeOnEveryLength) {
  std::string data;
  uint32_t x = 12345;
  for (int n = 0; n < 600; ++n) {
    EXPECT_EQ(Sha256Hex(data), Sha256HexScalar(data)) << "length " << n;
    x = x * 1664525u + 1013904223u;
    data.push_back(static_cast<char>(x >> 24));
  }
  // Incremental updates in odd pieces give the digest of the whole.
  Sha256 pieces;
  for (size_t i = 0; i < data.size(); i += 37) pieces.Update(std::string_view(data).substr(i, 37));
  EXPECT_EQ(pieces.HexDigest(), Sha256Hex(data));
  RecordProperty("sha_ni", Sha256UsesShaNi() ? "yes" : "no");
}

}  // namespace
}  // namespace studyrun
