#pragma once
// SHA-256 (FIPS 180-4), for the checksums loopscope writes: the frame manifests of videos
// and image sequences (docs/rendering.md, "Frame manifests") and the provenance of a report
// (docs/report.md). One implementation, no library: the loopscope binary links nothing for
// it. On x86-64 processors with the SHA extensions the compression runs on them (about 2 GB/s,
// so hashing a 1280x720 RGBA frame costs ~2 ms); elsewhere the portable code (~250 MB/s).
// Both give the same digest: the tests check the FIPS 180-4 examples on each.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "sim/base/status.h"

namespace loopscope {

using Sha256Digest = std::array<uint8_t, 32>;

class Sha256 {
 public:
  Sha256();
  void update(const void* data, size_t size);
  void update(std::string_view text) { update(text.data(), text.size()); }
  // The digest of everything given; the object is then reset for a new message.
  Sha256Digest finish();

  // Whether the SHA extensions are used on this machine; force_portable(true) turns them off
  // (tests compare both paths).
  static bool accelerated();
  static void force_portable(bool portable);

 private:
  void compress(const uint8_t* blocks, size_t count);
  std::array<uint32_t, 8> state_;
  std::array<uint8_t, 64> buffer_;
  size_t buffered_ = 0;
  uint64_t length_ = 0;  // bytes
};

// The SHA-256 of a file's bytes, streamed (a trace may be larger than memory). Errors:
// "cannot read <path>: <strerror>" (sim/base/file_io.h's wording).
Status sha256_file(const std::string& path, Sha256Digest* out);

// 64 lowercase hex digits.
std::string sha256_hex(const Sha256Digest& digest);
std::string sha256_hex(std::string_view data);
// Parses 64 hex digits (either case). False on anything else.
bool parse_sha256_hex(std::string_view text, Sha256Digest* out);

}  // namespace loopscope
