// Fuzz target: the co-simulation trace reader (sw/src/trace.cpp, parse_trace).
// Contract (sw/include/specvla/sw/trace.hpp): every input either parses or
// throws TraceError naming the offset; any other exception, a crash, a
// sanitizer report or a leak is a bug.
//
// Input: one control byte, then the file. Control bit 0 set: every CRC-32
// field is recomputed first, so mutations get past the checksums to the
// header JSON and record field checks behind them.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "specvla/sw/trace.hpp"

namespace {

uint32_t le32(const std::vector<uint8_t>& b, size_t at) {
  return uint32_t{b[at]} | uint32_t{b[at + 1]} << 8 | uint32_t{b[at + 2]} << 16 | uint32_t{b[at + 3]} << 24;
}

void put_le32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<uint8_t>(v >> (8 * i));
}

// Layout: docs/trace_format.md (16-byte file header + J bytes of JSON + CRC,
// then records of type, length N, payload, CRC).
void fix_crcs(std::vector<uint8_t>& b) {
  if (b.size() < 16) return;
  const uint64_t j = le32(b, 12);
  if (16 + j + 4 > b.size()) return;
  put_le32(b, 16 + j, specvla::sw::crc32(b.data(), 16 + j));
  for (uint64_t pos = 20 + j; pos + 8 <= b.size();) {
    const uint64_t n = le32(b, pos + 4);
    if (pos + 8 + n + 4 > b.size()) return;
    put_le32(b, pos + 8 + n, specvla::sw::crc32(b.data() + pos, 8 + n));
    pos += 12 + n;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  std::vector<uint8_t> bytes(data + 1, data + size);
  if (data[0] & 1) fix_crcs(bytes);
  try {
    const specvla::sw::Trace t = specvla::sw::parse_trace(bytes, "<fuzz>");
    (void)t;
  } catch (const specvla::sw::TraceError&) {
    // rejected with a message: the expected outcome for malformed input
  }
  return 0;
}
