// The provisional rsn_v1 framing: frames byte for byte against hand-built ones, and a parser
// that gives the same messages for any chunking and survives garbage, truncation, corruption.
#include "rfid_stereo_nav/core/drivers/rfid_protocol.h"

#include "rfid_stereo_nav/core/common/crc16.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

using Bytes = std::vector<std::uint8_t>;

// 0xFF, then @p body (length, opcode, [status], data), then its CRC-16/XMODEM high byte first.
Bytes frame(const Bytes& body)
{
  // Built without an initializer list: g++ 12 warns falsely (-Warray-bounds) on
  // Bytes{0xFF} followed by insert at -O3.
  Bytes f;
  f.reserve(body.size() + 3);
  f.push_back(0xFF);
  f.insert(f.end(), body.begin(), body.end());
  const std::uint16_t crc = crc16Xmodem(body.data(), body.size());
  f.push_back(static_cast<std::uint8_t>(crc >> 8));
  f.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  return f;
}

Bytes concat(std::initializer_list<Bytes> parts)
{
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Bytes memoryPattern()
{
  Bytes m(72);
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = static_cast<std::uint8_t>(3 * i + 1);
  return m;
}

RfidMessage inventory(std::uint8_t seq, std::vector<int> antennas)
{
  RfidMessage m;
  m.type = RfidMessageType::kInventoryRequest;
  m.seq = seq;
  m.antennas = std::move(antennas);
  return m;
}

RfidMessage report(std::uint8_t seq, int antenna, const std::string& id, bool rssi_valid,
                   int rssi_dbm, Bytes memory = {})
{
  RfidMessage m;
  m.type = RfidMessageType::kTagReport;
  m.seq = seq;
  m.antenna = antenna;
  m.tag_id = id;
  m.rssi_valid = rssi_valid;
  m.rssi_dbm = rssi_dbm;
  m.memory = std::move(memory);
  return m;
}

RfidMessage cycleEnd(std::uint8_t seq, int count)
{
  RfidMessage m;
  m.type = RfidMessageType::kCycleEnd;
  m.seq = seq;
  m.tag_count = count;
  return m;
}

RfidMessage withTag(RfidMessageType type, std::uint8_t seq, const std::string& id, Bytes memory)
{
  RfidMessage m;
  m.type = type;
  m.seq = seq;
  m.tag_id = id;
  m.memory = std::move(memory);
  return m;
}

RfidMessage error(std::uint8_t seq, std::uint16_t status, RfidMessageType failed)
{
  RfidMessage m;
  m.type = RfidMessageType::kError;
  m.seq = seq;
  m.status = status;
  m.failed_request = failed;
  return m;
}

std::vector<RfidMessage> parseAll(const Bytes& bytes, RfidCodecStats* stats = nullptr,
                                  std::size_t* pending = nullptr)
{
  RsnV1Codec codec;
  std::vector<RfidMessage> out;
  codec.feed(bytes.data(), bytes.size(), out);
  if (stats) *stats = codec.stats();
  if (pending) *pending = codec.pendingBytes();
  return out;
}

// A cycle: two reports on two antennas (one with memory, one without RSSI), the end, and a
// memory answer: every reader opcode but the error once.
Bytes sampleStream()
{
  RsnV1Codec c;
  return concat({c.encode(report(4, 0, "E2003412", true, -61)),
                 c.encode(report(4, 1, "0A", false, 0, memoryPattern())), c.encode(cycleEnd(4, 2)),
                 c.encode(withTag(RfidMessageType::kMemoryData, 5, "E2003412", memoryPattern())),
                 c.encode(error(6, 0x0400, RfidMessageType::kWriteMemoryRequest))});
}

std::vector<RfidMessage> sampleMessages()
{
  return {report(4, 0, "E2003412", true, -61), report(4, 1, "0A", false, 0, memoryPattern()),
          cycleEnd(4, 2), withTag(RfidMessageType::kMemoryData, 5, "E2003412", memoryPattern()),
          error(6, 0x0400, RfidMessageType::kWriteMemoryRequest)};
}

}  // namespace

TEST(RfidProtocol, InventoryRequestIsByteExact)
{
  // length 4 = seq, count, two antennas; requests carry no status.
  const Bytes expected = frame({0x04, 0x22, 0x07, 0x02, 0x00, 0x01});
  EXPECT_EQ(RsnV1Codec().encode(inventory(7, {0, 1})), expected);
}

TEST(RfidProtocol, TagReportsAreByteExact)
{
  RsnV1Codec c;
  // status 0x0000, seq 7, antenna 1, flags 0x01 (RSSI), -61 dBm = 0xC3, id of 4 bytes.
  EXPECT_EQ(c.encode(report(7, 1, "E2003412", true, -61)),
            frame({0x09, 0xA2, 0x00, 0x00, 0x07, 0x01, 0x01, 0xC3, 0x04, 0xE2, 0x00, 0x34, 0x12}));
  // No RSSI from the reader: flag clear and the RSSI byte 0, whatever the message held.
  EXPECT_EQ(c.encode(report(7, 0, "ab", false, -40)),
            frame({0x06, 0xA2, 0x00, 0x00, 0x07, 0x00, 0x00, 0x00, 0x01, 0xAB}));
  // With memory: flags 0x03, length 5 + 1 + 72 = 78.
  Bytes body{0x4E, 0xA2, 0x00, 0x00, 0x07, 0x02, 0x03, 0x80, 0x01, 0x5C};
  const Bytes mem = memoryPattern();
  body.insert(body.end(), mem.begin(), mem.end());
  EXPECT_EQ(c.encode(report(7, 2, "5C", true, -128, mem)), frame(body));
}

TEST(RfidProtocol, CycleEndMemoryAndErrorFramesAreByteExact)
{
  RsnV1Codec c;
  // 300 tags = 0x012C, high byte first.
  EXPECT_EQ(c.encode(cycleEnd(7, 300)), frame({0x03, 0xA3, 0x00, 0x00, 0x07, 0x01, 0x2C}));
  EXPECT_EQ(c.encode(withTag(RfidMessageType::kReadMemoryRequest, 9, "0102", {})),
            frame({0x04, 0x28, 0x09, 0x02, 0x01, 0x02}));
  const Bytes mem = memoryPattern();
  Bytes write_body{0x4C, 0x24, 0x0A, 0x02, 0x01, 0x02};
  write_body.insert(write_body.end(), mem.begin(), mem.end());
  EXPECT_EQ(c.encode(withTag(RfidMessageType::kWriteMemoryRequest, 10, "0102", mem)),
            frame(write_body));
  Bytes data_body{0x4C, 0xA8, 0x00, 0x00, 0x09, 0x02, 0x01, 0x02};
  data_body.insert(data_body.end(), mem.begin(), mem.end());
  EXPECT_EQ(c.encode(withTag(RfidMessageType::kMemoryData, 9, "0102", mem)), frame(data_body));
  EXPECT_EQ(c.encode(withTag(RfidMessageType::kWriteDone, 10, "0102", {})),
            frame({0x04, 0xA4, 0x00, 0x00, 0x0A, 0x02, 0x01, 0x02}));
  // Status 0x0400 (tag not found) answering the read opcode 0x28.
  EXPECT_EQ(c.encode(error(9, 0x0400, RfidMessageType::kReadMemoryRequest)),
            frame({0x02, 0xEE, 0x04, 0x00, 0x09, 0x28}));
}

TEST(RfidProtocol, TheDocumentedTestVectorsWithLiteralChecksums)
{
  // Checksums worked out apart from crc16Xmodem (a bitwise CRC-16/XMODEM in Python, checked on
  // "123456789" = 0x31C3); docs/rfid_reader_protocol.md lists the same vectors.
  RsnV1Codec c;
  EXPECT_EQ(c.encode(inventory(1, {0, 1})),
            (Bytes{0xFF, 0x04, 0x22, 0x01, 0x02, 0x00, 0x01, 0x42, 0x63}));
  EXPECT_EQ(c.encode(report(1, 1, "E2003412", true, -61)),
            (Bytes{0xFF, 0x09, 0xA2, 0x00, 0x00, 0x01, 0x01, 0x01, 0xC3, 0x04, 0xE2, 0x00, 0x34,
                   0x12, 0xF3, 0x35}));
  EXPECT_EQ(c.encode(cycleEnd(1, 0)),
            (Bytes{0xFF, 0x03, 0xA3, 0x00, 0x00, 0x01, 0x00, 0x00, 0xC0, 0x7A}));
  EXPECT_EQ(c.encode(withTag(RfidMessageType::kReadMemoryRequest, 2, "0102", {})),
            (Bytes{0xFF, 0x04, 0x28, 0x02, 0x02, 0x01, 0x02, 0x9C, 0x43}));
  EXPECT_EQ(c.encode(error(2, 0x0400, RfidMessageType::kReadMemoryRequest)),
            (Bytes{0xFF, 0x02, 0xEE, 0x04, 0x00, 0x02, 0x28, 0x76, 0x1D}));
}

TEST(RfidProtocol, EveryMessageParsesBackFromItsFrame)
{
  const std::vector<RfidMessage> all = {
      inventory(1, {3}),
      inventory(255, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 255}),
      report(2, 0, "E2003412", true, 127),
      report(2, 255, std::string(64, 'F'), false, 0, memoryPattern()),
      cycleEnd(2, 0),
      cycleEnd(2, 65535),
      withTag(RfidMessageType::kReadMemoryRequest, 3, "00", {}),
      withTag(RfidMessageType::kWriteMemoryRequest, 3, "DEADBEEF", memoryPattern()),
      withTag(RfidMessageType::kMemoryData, 3, "DEADBEEF", Bytes(72, 0)),
      withTag(RfidMessageType::kWriteDone, 3, "DEADBEEF", {}),
      error(4, 0x0100, RfidMessageType::kInventoryRequest),
      error(4, 0xFFFF, RfidMessageType::kWriteMemoryRequest),
  };
  RsnV1Codec c;
  for (const RfidMessage& m : all) {
    std::vector<RfidMessage> out;
    c.feed(c.encode(m).data(), c.encode(m).size(), out);
    ASSERT_EQ(out.size(), 1u) << toString(m.type);
    EXPECT_EQ(out[0], m) << toString(m.type);
  }
  EXPECT_EQ(c.stats().frames, all.size());
  EXPECT_EQ(c.stats().discarded_bytes, 0u);
  EXPECT_EQ(c.stats().resyncs, 0u);
  EXPECT_EQ(c.pendingBytes(), 0u);
}

TEST(RfidProtocol, LowerCaseIdsAreSentAndReadBackUpperCase)
{
  RsnV1Codec c;
  const Bytes f = c.encode(report(1, 0, "e2ab", true, -50));
  const std::vector<RfidMessage> out = parseAll(f);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].tag_id, "E2AB");
}

TEST(RfidProtocol, EverySplitGivesTheSameMessagesAndStats)
{
  const Bytes garbage{0x00, 0xFF, 0x13, 0x37, 0xFF, 0x03, 0xA3, 0x11};
  const Bytes stream = concat({garbage, sampleStream(), garbage, sampleStream()});
  RfidCodecStats whole_stats;
  const std::vector<RfidMessage> whole = parseAll(stream, &whole_stats);
  std::vector<RfidMessage> expected = sampleMessages();
  const std::vector<RfidMessage> twice = sampleMessages();
  expected.insert(expected.end(), twice.begin(), twice.end());
  ASSERT_EQ(whole, expected);

  for (std::size_t i = 0; i <= stream.size(); ++i) {
    RsnV1Codec c;
    std::vector<RfidMessage> out;
    c.feed(stream.data(), i, out);
    c.feed(stream.data() + i, stream.size() - i, out);
    ASSERT_EQ(out, expected) << "split at " << i;
    ASSERT_EQ(c.stats(), whole_stats) << "split at " << i;
  }
  RsnV1Codec bytewise;
  std::vector<RfidMessage> out;
  for (std::uint8_t b : stream) bytewise.feed(&b, 1, out);
  EXPECT_EQ(out, expected);
  EXPECT_EQ(bytewise.stats(), whole_stats);
}

TEST(RfidProtocol, EveryPairOfSplitsOfOneCycle)
{
  const Bytes stream = sampleStream();
  const std::vector<RfidMessage> expected = sampleMessages();
  for (std::size_t i = 0; i <= stream.size(); i += 3) {
    for (std::size_t j = i; j <= stream.size(); ++j) {
      RsnV1Codec c;
      std::vector<RfidMessage> out;
      c.feed(stream.data(), i, out);
      c.feed(stream.data() + i, j - i, out);
      c.feed(stream.data() + j, stream.size() - j, out);
      ASSERT_EQ(out, expected) << i << "," << j;
    }
  }
}

TEST(RfidProtocol, GarbageIsSkippedCountedAndResynchronised)
{
  // Garbage with false starts: a 0xFF before an unknown opcode, and one that claims a cycle end
  // (whose bytes run into the real frame and fail the checksum).
  const Bytes lead{0x12, 0x34, 0xFF, 0x03, 0x55, 0x00};
  const Bytes middle{0xFF, 0x03, 0xA3, 0x00, 0x00};
  RsnV1Codec c;
  const Bytes a = c.encode(cycleEnd(1, 0)), b = c.encode(report(2, 1, "01", true, -70));
  RfidCodecStats stats;
  std::size_t pending = 0;
  const std::vector<RfidMessage> out = parseAll(concat({lead, a, middle, b}), &stats, &pending);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], cycleEnd(1, 0));
  EXPECT_EQ(out[1], report(2, 1, "01", true, -70));
  EXPECT_EQ(stats.discarded_bytes, lead.size() + middle.size());
  EXPECT_EQ(stats.resyncs, 2u);
  EXPECT_GE(stats.crc_errors, 1u);
  EXPECT_GE(stats.bad_headers, 1u);
  EXPECT_EQ(pending, 0u);
}

TEST(RfidProtocol, TruncatedFrameIsDroppedAndTheNextOneStillParses)
{
  RsnV1Codec c;
  const Bytes full = c.encode(report(3, 0, "E2003412", true, -55));
  const Bytes cut(full.begin(), full.end() - 1);
  const Bytes next = c.encode(cycleEnd(3, 1));

  RfidCodecStats stats;
  const std::vector<RfidMessage> out = parseAll(concat({cut, next}), &stats);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], cycleEnd(3, 1));
  EXPECT_EQ(stats.discarded_bytes, cut.size());
  EXPECT_GE(stats.crc_errors, 1u);

  // At the end of the stream a truncated frame waits; reset() drops it (counted).
  RsnV1Codec waiting;
  std::vector<RfidMessage> none;
  waiting.feed(cut.data(), cut.size(), none);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(waiting.pendingBytes(), cut.size());
  waiting.reset();
  EXPECT_EQ(waiting.pendingBytes(), 0u);
  EXPECT_EQ(waiting.stats().discarded_bytes, cut.size());
  waiting.feed(next.data(), next.size(), none);
  ASSERT_EQ(none.size(), 1u);
}

TEST(RfidProtocol, AnyCorruptedByteLosesOnlyThatFrame)
{
  RsnV1Codec c;
  const Bytes victim = c.encode(report(5, 1, "E2003412", true, -66, memoryPattern()));
  const Bytes next = c.encode(cycleEnd(5, 1));
  for (std::size_t i = 0; i < victim.size(); ++i) {
    for (std::uint8_t flip : {0x01, 0x80, 0xFF}) {
      Bytes bad = victim;
      bad[i] ^= flip;
      RfidCodecStats stats;
      const std::vector<RfidMessage> out = parseAll(concat({bad, next}), &stats);
      ASSERT_EQ(out.size(), 1u) << "byte " << i << " flip " << int(flip);
      EXPECT_EQ(out[0], cycleEnd(5, 1)) << "byte " << i;
      EXPECT_EQ(stats.discarded_bytes, bad.size()) << "byte " << i;
    }
  }
}

TEST(RfidProtocol, OversizedOrUnknownHeadersDoNotStallTheParser)
{
  RsnV1Codec c;
  const Bytes good = c.encode(cycleEnd(8, 2));
  // 0xF0 data bytes would exceed every opcode's limit; 19 exceeds the inventory's (2 + 16);
  // 0x55 is no opcode. None may make the parser wait for the bytes it claims.
  for (const Bytes& header : {Bytes{0xFF, 0xF0, 0xA2}, Bytes{0xFF, 0x13, 0x22},
                              Bytes{0xFF, 0x02, 0xA3}, Bytes{0xFF, 0x03, 0x55}}) {
    RsnV1Codec p;
    std::vector<RfidMessage> out;
    const Bytes stream = concat({header, good});
    p.feed(stream.data(), stream.size(), out);
    ASSERT_EQ(out.size(), 1u) << int(header[1]) << " " << int(header[2]);
    EXPECT_EQ(out[0], cycleEnd(8, 2));
    EXPECT_EQ(p.stats().bad_headers, 1u);
    EXPECT_EQ(p.stats().discarded_bytes, header.size());
    EXPECT_EQ(p.pendingBytes(), 0u);
  }
}

TEST(RfidProtocol, PayloadsThatDoNotFitTheirOpcodeAreMalformed)
{
  const std::vector<Bytes> bodies = {
      // tag report whose id length (5) runs past its data
      {0x06, 0xA2, 0x00, 0x00, 0x01, 0x00, 0x01, 0xC0, 0x05, 0xAA},
      // reserved flag bit 0x04 set
      {0x06, 0xA2, 0x00, 0x00, 0x01, 0x00, 0x05, 0xC0, 0x01, 0xAA},
      // no RSSI flag but a non-zero RSSI byte
      {0x06, 0xA2, 0x00, 0x00, 0x01, 0x00, 0x00, 0xC0, 0x01, 0xAA},
      // id length 0
      {0x06, 0xA2, 0x00, 0x00, 0x01, 0x00, 0x01, 0xC0, 0x00, 0xAA},
      // inventory: count 3 but two antennas
      {0x04, 0x22, 0x01, 0x03, 0x00, 0x01},
      // inventory: count 0
      {0x03, 0x22, 0x01, 0x00, 0x00},
      // error with status 0
      {0x02, 0xEE, 0x00, 0x00, 0x01, 0x28},
      // error naming a reader opcode as the failed request
      {0x02, 0xEE, 0x04, 0x00, 0x01, 0xA2},
      // write done with one byte too many after the id
      {0x05, 0xA4, 0x00, 0x00, 0x01, 0x02, 0x01, 0x02, 0x03},
  };
  RsnV1Codec c;
  const Bytes good = c.encode(cycleEnd(9, 0));
  for (const Bytes& body : bodies) {
    RsnV1Codec p;
    std::vector<RfidMessage> out;
    const Bytes bad = frame(body);
    const Bytes stream = concat({bad, good});
    p.feed(stream.data(), stream.size(), out);
    ASSERT_EQ(out.size(), 1u) << "opcode " << int(body[1]);
    EXPECT_EQ(out[0], cycleEnd(9, 0));
    EXPECT_EQ(p.stats().malformed_frames, 1u) << "opcode " << int(body[1]);
    EXPECT_EQ(p.stats().crc_errors, 0u);
    EXPECT_EQ(p.stats().discarded_bytes, bad.size());
  }
}

TEST(RfidProtocol, HostileBytesStayBoundedAndAccounted)
{
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255), chunk(1, 300), kind(0, 9);
  RsnV1Codec c;
  const Bytes real = sampleStream();
  std::size_t fed = 0, real_frames = 0;
  std::vector<RfidMessage> out;
  for (int round = 0; round < 2000; ++round) {
    Bytes data(static_cast<std::size_t>(chunk(rng)));
    for (auto& b : data) {
      // Plenty of 0xFF and valid opcodes, so false starts are common.
      const int k = kind(rng);
      b = k == 0 ? 0xFF : k == 1 ? 0xA2 : static_cast<std::uint8_t>(byte(rng));
    }
    if (round % 10 == 0) {
      data.insert(data.end(), real.begin(), real.end());
      real_frames += sampleMessages().size();
    }
    c.feed(data.data(), data.size(), out);
    fed += data.size();
    ASSERT_LE(c.pendingBytes(), c.maxFrameBytes());
  }
  std::size_t in_frames = 0;
  for (const RfidMessage& m : out) in_frames += c.encode(m).size();
  EXPECT_EQ(in_frames + c.stats().discarded_bytes + c.pendingBytes(), fed);
  EXPECT_EQ(c.stats().frames, out.size());
  // Real frames right after garbage can be lost only to a false start that passes the CRC.
  EXPECT_GE(out.size(), real_frames * 9 / 10);
  EXPECT_GT(c.stats().crc_errors, 0u);
  EXPECT_GT(c.stats().bad_headers, 0u);
}

TEST(RfidProtocol, MaxFrameSizeFollowsTheLargestPayload)
{
  // tag report with a 32-byte id and memory: 5 + 32 + 72 data bytes, plus header, length,
  // opcode, status (2) and CRC (2).
  EXPECT_EQ(RsnV1Codec().maxFrameBytes(), 3u + 2u + 109u + 2u);
  const RfidMessage biggest = report(1, 0, std::string(64, 'A'), true, -1, memoryPattern());
  EXPECT_EQ(RsnV1Codec().encode(biggest).size(), RsnV1Codec().maxFrameBytes());
}

TEST(RfidProtocol, EncodeRefusesWhatTheFramingCannotCarry)
{
  RsnV1Codec c;
  EXPECT_THROW(c.encode(report(1, 0, "XYZ1", true, 0)), std::invalid_argument);
  EXPECT_THROW(c.encode(report(1, 0, "ABC", true, 0)), std::invalid_argument);
  EXPECT_THROW(c.encode(report(1, 0, "", true, 0)), std::invalid_argument);
  EXPECT_THROW(c.encode(report(1, 0, std::string(66, 'A'), true, 0)), std::invalid_argument);
  EXPECT_THROW(c.encode(report(1, 0, "AA", true, 128)), std::invalid_argument);
  EXPECT_THROW(c.encode(report(1, 256, "AA", true, 0)), std::invalid_argument);
  EXPECT_THROW(c.encode(report(1, 0, "AA", true, 0, Bytes(71))), std::invalid_argument);
  EXPECT_THROW(c.encode(inventory(1, {})), std::invalid_argument);
  EXPECT_THROW(c.encode(inventory(1, std::vector<int>(17, 0))), std::invalid_argument);
  EXPECT_THROW(c.encode(inventory(1, {-1})), std::invalid_argument);
  EXPECT_THROW(c.encode(cycleEnd(1, 65536)), std::invalid_argument);
  EXPECT_THROW(c.encode(withTag(RfidMessageType::kMemoryData, 1, "AA", {})), std::invalid_argument);
  EXPECT_THROW(c.encode(error(1, 0, RfidMessageType::kInventoryRequest)), std::invalid_argument);
  EXPECT_THROW(c.encode(error(1, 1, RfidMessageType::kCycleEnd)), std::invalid_argument);
}

TEST(RfidProtocol, FactoryKnowsRsnV1AndNamesItForAnUnknownName)
{
  const auto codec = makeRfidCodec("rsn_v1");
  ASSERT_NE(codec, nullptr);
  EXPECT_EQ(codec->name(), "rsn_v1");
  try {
    makeRfidCodec("kenwood_s1500");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("kenwood_s1500"), std::string::npos) << what;
    EXPECT_NE(what.find("rsn_v1"), std::string::npos) << what;
  }
}

TEST(RfidProtocol, HexHelpers)
{
  const Bytes b{0x00, 0x0A, 0xFF, 0x5C};
  EXPECT_EQ(tagIdToHex(b.data(), b.size()), "000AFF5C");
  Bytes back;
  ASSERT_TRUE(tagIdFromHex("000aff5C", back));
  EXPECT_EQ(back, b);
  Bytes untouched{1};
  EXPECT_FALSE(tagIdFromHex("ABC", untouched));
  EXPECT_FALSE(tagIdFromHex("0G", untouched));
  EXPECT_EQ(untouched, Bytes{1});
  EXPECT_TRUE(isCanonicalTagId("E2003412"));
  EXPECT_FALSE(isCanonicalTagId("e2003412"));
  EXPECT_FALSE(isCanonicalTagId(""));
  EXPECT_FALSE(isCanonicalTagId(std::string(66, 'A')));
  EXPECT_EQ(describeRfidStatus(0x0400), "0x0400 tag not found");
  EXPECT_EQ(describeRfidStatus(0x1234), "0x1234 unknown");
}
