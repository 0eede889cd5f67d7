#pragma once
// SHA-256 (FIPS 180-4) of a byte string, as 64 lower-case hex digits. Used for
// case content hashes and the study-text hash: stable across platforms.
#include <string>
#include <string_view>

namespace studyrun {
std::string Sha256Hex(std::string_view data);
}
