// libFuzzer target for the RFID reader codec (rsn_v1 through makeRfidCodec): arbitrary bytes
// in arbitrary chunks must give the same messages and stats as one feed, stay bounded, account
// for every byte, and every message must re-encode to a frame that parses back to itself.
//
// Input layout: byte 0, low nibble = k, the number of chunk-size bytes that follow; those k
// bytes are the chunk sizes used in turn (0 = an empty feed); the rest is the byte stream.
// Seeds: fuzz/corpus/rfid/.

#include "rfid_stereo_nav/core/drivers/rfid_protocol.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

void check(bool ok, const char* what)
{
  if (!ok) {
    std::fprintf(stderr, "rfid_protocol_fuzz: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0) return 0;
  const std::size_t k = std::min<std::size_t>(data[0] & 0x0F, size - 1);
  const std::uint8_t* sizes = data + 1;
  const std::uint8_t* stream = data + 1 + k;
  const std::size_t n = size - 1 - k;

  const auto whole = makeRfidCodec("rsn_v1");
  std::vector<RfidMessage> expected;
  whole->feed(stream, n, expected);

  const auto chunked = makeRfidCodec("rsn_v1");
  std::vector<RfidMessage> got;
  std::size_t at = 0;
  for (std::size_t i = 0; at < n; ++i) {
    const std::size_t chunk = std::min<std::size_t>(k == 0 ? 1 : sizes[i % k], n - at);
    chunked->feed(stream + at, chunk, got);
    at += chunk;
    if (chunk == 0) {
      // An empty feed must be harmless; one byte after it keeps the walk moving.
      chunked->feed(stream + at, 1, got);
      ++at;
    }
    check(chunked->pendingBytes() <= chunked->maxFrameBytes(), "pending beyond a frame");
  }

  check(got == expected, "chunking changed the messages");
  check(chunked->stats() == whole->stats(), "chunking changed the stats");
  check(chunked->pendingBytes() == whole->pendingBytes(), "chunking changed the pending bytes");
  check(whole->stats().frames == expected.size(), "frames counted != messages");

  std::size_t in_frames = 0;
  for (const RfidMessage& m : expected) {
    const std::vector<std::uint8_t> frame = whole->encode(m);
    in_frames += frame.size();
    const auto again = makeRfidCodec("rsn_v1");
    std::vector<RfidMessage> back;
    again->feed(frame.data(), frame.size(), back);
    check(back.size() == 1 && back[0] == m, "a parsed message does not re-encode to itself");
  }
  check(in_frames + whole->stats().discarded_bytes + whole->pendingBytes() == n,
        "bytes not accounted for");
  return 0;
}
