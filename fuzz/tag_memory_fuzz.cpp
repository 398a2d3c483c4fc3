// libFuzzer target for the 72-byte tag memory layout: decodeTagMemory on arbitrary bytes must
// not crash, and whenever it succeeds, encodeTagMemory of the result must give the input back
// byte for byte (one canonical encoding per description). Each 72-byte input is tried twice:
// as given, and with its CRC repaired, so the field checks behind the checksum get exercised.
// Seeds: fuzz/corpus/tag_memory/.

#include "rfid_stereo_nav/core/common/crc16.h"
#include "rfid_stereo_nav/core/drivers/tag_memory.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

void roundTrip(const std::vector<std::uint8_t>& bytes)
{
  TagDescription d;
  if (decodeTagMemory(bytes, d) != TagMemoryStatus::kOk) return;
  const auto again = encodeTagMemory(d);
  if (!std::equal(again.begin(), again.end(), bytes.begin(), bytes.end())) {
    std::fprintf(stderr, "tag_memory_fuzz: encode(decode(x)) != x\n");
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<std::uint8_t> bytes(data, data + size);
  roundTrip(bytes);
  if (size == kTagMemoryBytes) {
    // The layout's CRC sits in bytes 70-71, little-endian (docs/tag_memory.md).
    const std::uint16_t crc = crc16Xmodem(bytes.data(), kTagMemoryBytes - 2);
    bytes[70] = static_cast<std::uint8_t>(crc & 0xFF);
    bytes[71] = static_cast<std::uint8_t>(crc >> 8);
    roundTrip(bytes);
  }
  return 0;
}
