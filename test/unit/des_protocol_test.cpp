#include "rfid_stereo_nav/core/drivers/des_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "rfid_stereo_nav/core/common/yaml_params.h"

using namespace rfid_stereo_nav::core;

namespace
{

using Bytes = std::vector<std::uint8_t>;

// Feeds @p bytes and returns the events, one per byte.
std::vector<DesFrameParser::Event> feedAll(DesFrameParser& parser, const Bytes& bytes)
{
  std::vector<DesFrameParser::Event> events;
  for (std::uint8_t b : bytes) events.push_back(parser.feed(b));
  return events;
}

}  // namespace

// docs/des_protocol.md, "Test vectors": whole host byte streams.
TEST(DesProtocol, VectorReadSysStatus)
{
  EXPECT_EQ(encodeDesFrame(des_command::readSysStatus()),
            (Bytes{0x01, 0x00, 0x00, 0x00, 0xB4, 0x76}));
}

TEST(DesProtocol, VectorEnable1)
{
  EXPECT_EQ(encodeDesFrame(des_command::enable(true)), (Bytes{0x05, 0x00, 0x01, 0x00, 0x64, 0xAC}));
}

TEST(DesProtocol, VectorSetVelocityPlus1000)
{
  EXPECT_EQ(encodeDesFrame(des_command::setVelocity(1000)),
            (Bytes{0x21, 0x00, 0xE8, 0x03, 0x8F, 0x68}));
}

TEST(DesProtocol, VectorSetVelocityMinus1000)
{
  EXPECT_EQ(encodeDesFrame(des_command::setVelocity(-1000)),
            (Bytes{0x21, 0x00, 0x18, 0xFC, 0x6F, 0x84}));
}

TEST(DesProtocol, VectorReadVelocityIsMustMean)
{
  EXPECT_EQ(encodeDesFrame(des_command::readVelocityIsMust(DesSampling::kMean)),
            (Bytes{0x28, 0x00, 0x00, 0x00, 0x8D, 0xB2}));
}

TEST(DesProtocol, VectorReadTempParam143As16Bit)
{
  EXPECT_EQ(encodeDesFrame(des_command::readTempParam(143, DesParamFormat::k16Bit)),
            (Bytes{0x14, 0x01, 0x8F, 0x00, 0x00, 0x00, 0x1F, 0xA1}));
}

TEST(DesProtocol, VectorReadTempParam136As32Bit)
{
  EXPECT_EQ(encodeDesFrame(des_command::readTempParam(136, DesParamFormat::k32Bit)),
            (Bytes{0x14, 0x01, 0x88, 0x00, 0x01, 0x00, 0xAE, 0x34}));
}

TEST(DesProtocol, VectorAnswerStatus0x0400)
{
  const Bytes wire{0x00, 0x00, 0x00, 0x04, 0xC4, 0xCC};
  EXPECT_EQ(encodeDesFrame(desAnswerFrame({0x0400})), wire);
  DesFrame frame;
  ASSERT_EQ(decodeDesFrame(wire.data(), wire.size(), frame), DesDecodeStatus::kOk);
  EXPECT_EQ(frame.opcode, 0x00);
  ASSERT_EQ(decodeDesWordAnswer(frame), std::optional<std::uint16_t>(0x0400));
  const DesStatus s = decodeDesStatus(*decodeDesWordAnswer(frame));
  EXPECT_TRUE(s.enabled);
  EXPECT_FALSE(s.error);
  EXPECT_FALSE(s.braking);
}

TEST(DesProtocol, VectorAnswerIsMust1000)
{
  const Bytes wire{0x00, 0x01, 0xE8, 0x03, 0xE8, 0x03, 0x68, 0x11};
  EXPECT_EQ(encodeDesFrame(desAnswerFrame({1000, 1000})), wire);
  DesFrameParser parser(DesFrameParser::Mode::kAnswer);
  const auto events = feedAll(parser, wire);
  EXPECT_EQ(events.front(), DesFrameParser::Event::kOpCode);
  EXPECT_EQ(events.back(), DesFrameParser::Event::kFrame);
  const auto v = decodeDesVelocityAnswer(parser.frame());
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->actual_rpm, 1000);
  EXPECT_EQ(v->setpoint_rpm, 1000);
}

TEST(DesProtocol, BodyIsWhatFollowsTheOpcodeHandshake)
{
  // The '|' of the vectors: opcode alone, then LenM1, words and CRC.
  EXPECT_EQ(encodeDesFrameBody(des_command::setVelocity(1000)),
            (Bytes{0x00, 0xE8, 0x03, 0x8F, 0x68}));
  EXPECT_EQ(desFrameCrc(des_command::readSysStatus()), 0x76B4);
}

TEST(DesProtocol, ParameterlessCommandsSendTheDummyWord)
{
  // Expected bytes computed from the CRC definition of PROTOCOLS.md (independent script).
  EXPECT_EQ(encodeDesFrame(des_command::readError()), (Bytes{0x02, 0x00, 0x00, 0x00, 0x68, 0xED}));
  EXPECT_EQ(encodeDesFrame(des_command::clearError()), (Bytes{0x03, 0x00, 0x00, 0x00, 0xDC, 0x9B}));
  EXPECT_EQ(encodeDesFrame(des_command::reset()), (Bytes{0x04, 0x00, 0x00, 0x00, 0xF1, 0xCA}));
  EXPECT_EQ(encodeDesFrame(des_command::resetTempParam()),
            (Bytes{0x16, 0x00, 0x00, 0x00, 0x3E, 0x3C}));
  EXPECT_EQ(encodeDesFrame(des_command::saveTempParam()),
            (Bytes{0x17, 0x00, 0x00, 0x00, 0x8A, 0x4A}));
  EXPECT_EQ(encodeDesFrame(des_command::readVersion()),
            (Bytes{0x1A, 0x00, 0x00, 0x00, 0x0C, 0x73}));
  EXPECT_EQ(encodeDesFrame(des_command::stopMotion()), (Bytes{0x23, 0x00, 0x00, 0x00, 0x92, 0xAC}));
}

TEST(DesProtocol, CommandsWithOneParameter)
{
  EXPECT_EQ(encodeDesFrame(des_command::enable(false)),
            (Bytes{0x05, 0x00, 0x00, 0x00, 0x45, 0xBC}));
  EXPECT_EQ(encodeDesFrame(des_command::setCurrent(-500)),
            (Bytes{0x22, 0x00, 0x0C, 0xFE, 0x64, 0x2B}));
  EXPECT_EQ(encodeDesFrame(des_command::readVelocityIsMust(DesSampling::kRealTime)),
            (Bytes{0x28, 0x00, 0x01, 0x00, 0xAC, 0xA2}));
  EXPECT_EQ(encodeDesFrame(des_command::readCurrentIsMust(DesSampling::kMean)),
            (Bytes{0x29, 0x00, 0x00, 0x00, 0x39, 0xC4}));
}

TEST(DesProtocol, SetTempParam16)
{
  // ParNb 20, format 0, value 500: three words, LenM1 = 2.
  EXPECT_EQ(encodeDesFrame(des_command::setTempParam16(20, 500)),
            (Bytes{0x15, 0x02, 0x14, 0x00, 0x00, 0x00, 0xF4, 0x01, 0x1F, 0x04}));
}

TEST(DesProtocol, SetTempParam32LowWordFirst)
{
  EXPECT_EQ(encodeDesFrame(des_command::setTempParam32(143, 0x12345678, DesWordOrder::kLowFirst)),
            (Bytes{0x15, 0x03, 0x8F, 0x00, 0x01, 0x00, 0x78, 0x56, 0x34, 0x12, 0x2E, 0xC0}));
}

TEST(DesProtocol, SetTempParam32HighWordFirst)
{
  EXPECT_EQ(encodeDesFrame(des_command::setTempParam32(143, 0x12345678, DesWordOrder::kHighFirst)),
            (Bytes{0x15, 0x03, 0x8F, 0x00, 0x01, 0x00, 0x34, 0x12, 0x78, 0x56, 0xCF, 0x44}));
}

TEST(DesProtocol, Value32BothWordOrders)
{
  EXPECT_EQ(splitDesValue32(0x12345678, DesWordOrder::kLowFirst),
            (std::array<std::uint16_t, 2>{0x5678, 0x1234}));
  EXPECT_EQ(splitDesValue32(0x12345678, DesWordOrder::kHighFirst),
            (std::array<std::uint16_t, 2>{0x1234, 0x5678}));
  EXPECT_EQ(joinDesValue32(0x5678, 0x1234, DesWordOrder::kLowFirst), 0x12345678u);
  EXPECT_EQ(joinDesValue32(0x5678, 0x1234, DesWordOrder::kHighFirst), 0x56781234u);
  for (std::uint32_t v : {0u, 1u, 0xFFFFu, 0x10000u, 0x80000000u, 0xFFFFFFFFu}) {
    for (DesWordOrder o : {DesWordOrder::kLowFirst, DesWordOrder::kHighFirst}) {
      const auto w = splitDesValue32(v, o);
      EXPECT_EQ(joinDesValue32(w[0], w[1], o), v);
    }
  }
}

TEST(DesProtocol, Answer32BitDecodesPerWordOrder)
{
  const Bytes wire{0x00, 0x01, 0x78, 0x56, 0x34, 0x12, 0x9C, 0x9A};
  DesFrame frame;
  ASSERT_EQ(decodeDesFrame(wire.data(), wire.size(), frame), DesDecodeStatus::kOk);
  EXPECT_EQ(decodeDesValue32Answer(frame, DesWordOrder::kLowFirst),
            std::optional<std::uint32_t>(0x12345678u));
  EXPECT_EQ(decodeDesValue32Answer(frame, DesWordOrder::kHighFirst),
            std::optional<std::uint32_t>(0x56781234u));
  EXPECT_FALSE(decodeDesValue32Answer(desAnswerFrame({1}), DesWordOrder::kLowFirst).has_value());
}

TEST(DesProtocol, VersionAndNegativeVelocityAnswers)
{
  const Bytes version{0x00, 0x03, 0x10, 0x20, 0x10, 0x60, 0x01, 0x00, 0x00, 0x01, 0x14, 0x3E};
  DesFrame frame;
  ASSERT_EQ(decodeDesFrame(version.data(), version.size(), frame), DesDecodeStatus::kOk);
  const auto v = decodeDesVersionAnswer(frame);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->software, 0x2010);
  EXPECT_EQ(v->hardware, 0x6010);
  EXPECT_EQ(v->application_number, 0x0001);
  EXPECT_EQ(v->application_version, 0x0100);

  const Bytes vel{0x00, 0x01, 0x18, 0xFC, 0x50, 0xFB, 0x22, 0x05};
  ASSERT_EQ(decodeDesFrame(vel.data(), vel.size(), frame), DesDecodeStatus::kOk);
  const auto s = decodeDesVelocityAnswer(frame);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->actual_rpm, -1000);
  EXPECT_EQ(s->setpoint_rpm, -1200);
  const auto c = decodeDesCurrentAnswer(frame);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->actual_ma, -1000);
  EXPECT_FALSE(decodeDesVersionAnswer(frame).has_value());
}

TEST(DesProtocol, StatusBitsOneByOne)
{
  const struct
  {
    int bit;
    bool DesStatus::*field;
  } bits[] = {
      {0, &DesStatus::index_found},
      {1, &DesStatus::hall_found},
      {2, &DesStatus::rotor_position_found},
      {3, &DesStatus::eeprom_write},
      {7, &DesStatus::current_limited},
      {8, &DesStatus::large_current},
      {9, &DesStatus::error},
      {10, &DesStatus::enabled},
      {12, &DesStatus::current_offsets_detected},
      {13, &DesStatus::braking},
  };
  for (const auto& b : bits) {
    const auto word = static_cast<std::uint16_t>(1u << b.bit);
    const DesStatus s = decodeDesStatus(word);
    for (const auto& other : bits) {
      EXPECT_EQ(s.*(other.field), other.bit == b.bit) << "word bit " << b.bit;
    }
    EXPECT_EQ(s.power_stage, 0);
    EXPECT_EQ(s.raw, word);
    EXPECT_EQ(encodeDesStatus(s), word);
  }
  EXPECT_EQ(decodeDesStatus(0x4000).power_stage, 1);
  EXPECT_EQ(decodeDesStatus(0x8000).power_stage, 2);
  EXPECT_EQ(decodeDesStatus(0xC000).power_stage, 3);
  EXPECT_EQ(encodeDesStatus(decodeDesStatus(0xC000)), 0xC000);
  // Undocumented bits 4-6 and 11 survive in raw but are not named.
  EXPECT_EQ(decodeDesStatus(0x0870).raw, 0x0870);
  EXPECT_FALSE(decodeDesStatus(0x0870).enabled);
}

TEST(DesProtocol, StatusDescription)
{
  EXPECT_EQ(describeDesStatus(0), "none");
  EXPECT_EQ(describeDesStatus(0x0400), "enabled by software");
  EXPECT_EQ(describeDesStatus(0x2200), "error, braking");
  EXPECT_NE(describeDesStatus(0x8000).find("power stage 2"), std::string::npos);
  EXPECT_NE(describeDesStatus(0x0010).find("status bit 4"), std::string::npos);
}

TEST(DesProtocol, ErrorBitsOneByOne)
{
  const struct
  {
    int bit;
    bool DesErrors::*field;
    const char* text;
  } bits[] = {
      {0, &DesErrors::hall_offset_detection, "hall/offset detection"},
      {1, &DesErrors::index_processing, "index processing"},
      {2, &DesErrors::wrong_encoder_resolution, "wrong encoder resolution"},
      {3, &DesErrors::hall_sensor3_not_found, "hall sensor 3 not found"},
      {4, &DesErrors::over_current, "over-current"},
      {5, &DesErrors::over_voltage, "over-voltage"},
      {6, &DesErrors::over_speed, "over-speed"},
      {7, &DesErrors::supply_voltage_low, "supply voltage too low"},
      {8, &DesErrors::angle_detection, "angle detection"},
  };
  for (const auto& b : bits) {
    const auto word = static_cast<std::uint16_t>(1u << b.bit);
    const DesErrors e = decodeDesErrors(word);
    for (const auto& other : bits) {
      EXPECT_EQ(e.*(other.field), other.bit == b.bit) << "word bit " << b.bit;
    }
    EXPECT_TRUE(e.any());
    EXPECT_EQ(e.unknown_bits, 0);
    EXPECT_EQ(describeDesErrors(word), b.text);
  }
}

TEST(DesProtocol, ErrorDescription)
{
  EXPECT_EQ(describeDesErrors(0), "no error");
  EXPECT_FALSE(decodeDesErrors(0).any());
  EXPECT_EQ(describeDesErrors(0x0090), "over-current, supply voltage too low");
  const DesErrors unknown = decodeDesErrors(0x0200);
  EXPECT_EQ(unknown.unknown_bits, 0x0200);
  EXPECT_TRUE(unknown.any());
  EXPECT_EQ(describeDesErrors(0x0200), "unknown error bit 9");
}

TEST(DesProtocol, ErrorAnswerFrame)
{
  const Bytes wire{0x00, 0x00, 0x90, 0x00, 0xB9, 0x83};
  DesFrame frame;
  ASSERT_EQ(decodeDesFrame(wire.data(), wire.size(), frame), DesDecodeStatus::kOk);
  const DesErrors e = decodeDesErrors(*decodeDesWordAnswer(frame));
  EXPECT_TRUE(e.over_current);
  EXPECT_TRUE(e.supply_voltage_low);
  EXPECT_FALSE(e.over_voltage);
}

TEST(DesProtocol, OpCodeTable)
{
  const std::uint8_t known[] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x14, 0x15, 0x16,
                                0x17, 0x1A, 0x21, 0x22, 0x23, 0x28, 0x29};
  int count = 0;
  for (int b = 0; b < 256; ++b) {
    if (isKnownDesOpCode(static_cast<std::uint8_t>(b))) ++count;
  }
  EXPECT_EQ(count, 15);
  for (std::uint8_t b : known) {
    EXPECT_TRUE(isKnownDesOpCode(b)) << int(b);
    EXPECT_STRNE(toString(static_cast<DesOpCode>(b)), "unknown");
  }
  EXPECT_FALSE(isKnownDesOpCode(0x00));
  EXPECT_FALSE(isKnownDesOpCode(kDesAck));
  EXPECT_FALSE(isKnownDesOpCode(kDesNak));
  EXPECT_STREQ(toString(DesOpCode::kStopMotion), "StopMotion");
  EXPECT_STREQ(toString(static_cast<DesOpCode>(0x99)), "unknown");
  EXPECT_TRUE(desHasAnswer(DesOpCode::kReadSysStatus));
  EXPECT_TRUE(desHasAnswer(DesOpCode::kReadCurrentIsMust));
  EXPECT_FALSE(desHasAnswer(DesOpCode::kSetTempParam));
  EXPECT_FALSE(desHasAnswer(DesOpCode::kStopMotion));
}

TEST(DesProtocol, AnswerLengthsPerCommand)
{
  EXPECT_EQ(desAnswerWords(des_command::readSysStatus()), 1u);
  EXPECT_EQ(desAnswerWords(des_command::readError()), 1u);
  EXPECT_EQ(desAnswerWords(des_command::readTempParam(143, DesParamFormat::k16Bit)), 1u);
  EXPECT_EQ(desAnswerWords(des_command::readTempParam(143, DesParamFormat::k32Bit)), 2u);
  EXPECT_EQ(desAnswerWords(des_command::readVersion()), 4u);
  EXPECT_EQ(desAnswerWords(des_command::readVelocityIsMust(DesSampling::kMean)), 2u);
  EXPECT_EQ(desAnswerWords(des_command::readCurrentIsMust(DesSampling::kRealTime)), 2u);
  EXPECT_EQ(desAnswerWords(des_command::setVelocity(5)), 0u);
  EXPECT_EQ(desAnswerWords(des_command::enable(true)), 0u);
  EXPECT_EQ(desAnswerWords(des_command::setTempParam32(1, 2, DesWordOrder::kLowFirst)), 0u);
}

TEST(DesProtocol, RequestWellFormedness)
{
  EXPECT_TRUE(desRequestWellFormed(des_command::enable(true)));
  EXPECT_FALSE(desRequestWellFormed(DesFrame{0x05, {2}}));
  EXPECT_FALSE(desRequestWellFormed(DesFrame{0x14, {143}}));
  EXPECT_FALSE(desRequestWellFormed(DesFrame{0x14, {143, 2}}));
  EXPECT_FALSE(desRequestWellFormed(DesFrame{0x15, {143, 1, 7}}));  // 32 bit needs 2 words
  EXPECT_TRUE(desRequestWellFormed(des_command::setTempParam16(1, 7)));
  EXPECT_FALSE(desRequestWellFormed(DesFrame{0x28, {3}}));
  EXPECT_FALSE(desRequestWellFormed(DesFrame{0x99, {0}}));
  EXPECT_FALSE(desRequestWellFormed(DesFrame{0x01, {}}));
  EXPECT_EQ(desAnswerWords(DesFrame{0x14, {143, 2}}), 0u);
}

TEST(DesProtocol, FramesNeedOneTo256Words)
{
  EXPECT_THROW(encodeDesFrame(DesFrame{0x01, {}}), std::invalid_argument);
  EXPECT_THROW(encodeDesFrame(DesFrame{0x01, std::vector<std::uint16_t>(257, 0)}),
               std::invalid_argument);
  const Bytes longest = encodeDesFrame(DesFrame{0x00, std::vector<std::uint16_t>(256, 0xABCD)});
  EXPECT_EQ(longest.size(), kDesMaxFrameBytes);
  EXPECT_EQ(longest[1], 0xFF);
  DesFrame back;
  ASSERT_EQ(decodeDesFrame(longest.data(), longest.size(), back), DesDecodeStatus::kOk);
  EXPECT_EQ(back.words.size(), 256u);
}

TEST(DesProtocol, OneShotDecodeStatuses)
{
  const Bytes good{0x00, 0x00, 0x00, 0x04, 0xC4, 0xCC};
  DesFrame frame{0x77, {1, 2}};
  for (std::size_t n = 0; n < good.size(); ++n) {
    EXPECT_EQ(decodeDesFrame(good.data(), n, frame), DesDecodeStatus::kTruncated) << n;
  }
  EXPECT_EQ(frame, (DesFrame{0x77, {1, 2}}));  // untouched unless kOk
  Bytes trailing = good;
  trailing.push_back(0x4F);
  EXPECT_EQ(decodeDesFrame(trailing.data(), trailing.size(), frame),
            DesDecodeStatus::kTrailingBytes);
  Bytes bad = good;
  bad[4] ^= 0x01;
  EXPECT_EQ(decodeDesFrame(bad.data(), bad.size(), frame), DesDecodeStatus::kCrcError);
  EXPECT_STREQ(toString(DesDecodeStatus::kCrcError), "CRC error");
}

TEST(DesProtocol, ParserReportsOpCodeThenFrame)
{
  DesFrameParser parser(DesFrameParser::Mode::kRequest);
  EXPECT_TRUE(parser.idle());
  const auto events = feedAll(parser, {0x14, 0x01, 0x8F, 0x00, 0x00, 0x00, 0x1F, 0xA1});
  ASSERT_EQ(events.size(), 8u);
  EXPECT_EQ(events[0], DesFrameParser::Event::kOpCode);
  for (std::size_t i = 1; i < 7; ++i) EXPECT_EQ(events[i], DesFrameParser::Event::kNone) << i;
  EXPECT_EQ(events[7], DesFrameParser::Event::kFrame);
  EXPECT_TRUE(parser.idle());
  EXPECT_EQ(parser.frame(), des_command::readTempParam(143, DesParamFormat::k16Bit));
  EXPECT_EQ(parser.receivedCrc(), 0xA11F);
}

TEST(DesProtocol, AnswerParserSkipsBytesBeforeTheAnswerOpCode)
{
  DesFrameParser parser(DesFrameParser::Mode::kAnswer);
  EXPECT_EQ(parser.feed(0x4F), DesFrameParser::Event::kUnexpectedByte);
  EXPECT_EQ(parser.feed(0x21), DesFrameParser::Event::kUnexpectedByte);
  EXPECT_TRUE(parser.idle());
  const auto events = feedAll(parser, {0x00, 0x00, 0x00, 0x04, 0xC4, 0xCC});
  EXPECT_EQ(events.front(), DesFrameParser::Event::kOpCode);
  EXPECT_EQ(events.back(), DesFrameParser::Event::kFrame);
  EXPECT_EQ(parser.frame().words, (std::vector<std::uint16_t>{0x0400}));
}

TEST(DesProtocol, ParserWaitsOnTruncatedFrames)
{
  const Bytes wire{0x00, 0x01, 0xE8, 0x03, 0xE8, 0x03, 0x68, 0x11};
  DesFrameParser parser(DesFrameParser::Mode::kAnswer);
  const auto events = feedAll(parser, Bytes(wire.begin(), wire.end() - 1));
  for (std::size_t i = 1; i < events.size(); ++i)
    EXPECT_EQ(events[i], DesFrameParser::Event::kNone);
  EXPECT_FALSE(parser.idle());
  parser.reset();
  EXPECT_TRUE(parser.idle());
  EXPECT_EQ(feedAll(parser, wire).back(), DesFrameParser::Event::kFrame);
}

TEST(DesProtocol, EveryCorruptedByteOfAFrameIsCaught)
{
  const Bytes wire{0x00, 0x01, 0xE8, 0x03, 0xE8, 0x03, 0x68, 0x11};
  // Any single-bit flip after the opcode: a wrong CRC, or (LenM1 changed) a frame that is not
  // complete yet. Never a good frame.
  for (std::size_t i = 1; i < wire.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      Bytes bad = wire;
      bad[i] = static_cast<std::uint8_t>(bad[i] ^ (1u << bit));
      DesFrameParser parser(DesFrameParser::Mode::kAnswer);
      const auto events = feedAll(parser, bad);
      for (auto e : events) EXPECT_NE(e, DesFrameParser::Event::kFrame) << i << "/" << bit;
      if (i != 1) {
        EXPECT_EQ(events.back(), DesFrameParser::Event::kCrcError) << i << "/" << bit;
        EXPECT_NE(parser.receivedCrc(), parser.computedCrc());
      }
    }
  }
}

TEST(DesProtocol, ParserResynchronisesAfterACrcError)
{
  DesFrameParser parser(DesFrameParser::Mode::kAnswer);
  const Bytes bad{0x00, 0x00, 0x00, 0x04, 0xC4, 0xCD};
  EXPECT_EQ(feedAll(parser, bad).back(), DesFrameParser::Event::kCrcError);
  EXPECT_TRUE(parser.idle());
  const Bytes good{0x00, 0x00, 0x00, 0x04, 0xC4, 0xCC};
  EXPECT_EQ(feedAll(parser, good).back(), DesFrameParser::Event::kFrame);
}

TEST(DesProtocol, ParserSurvivesRandomGarbage)
{
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  for (auto mode : {DesFrameParser::Mode::kAnswer, DesFrameParser::Mode::kRequest}) {
    DesFrameParser parser(mode);
    int frames = 0;
    for (int i = 0; i < 200000; ++i) {
      const auto b = static_cast<std::uint8_t>(byte(rng));
      const DesFrameParser::Event e = parser.feed(b);
      if (e == DesFrameParser::Event::kFrame || e == DesFrameParser::Event::kCrcError) {
        const DesFrame& f = parser.frame();
        ASSERT_GE(f.words.size(), 1u);
        ASSERT_LE(f.words.size(), kDesMaxWords);
        EXPECT_EQ(parser.computedCrc(), desFrameCrc(f));
        EXPECT_EQ(e == DesFrameParser::Event::kFrame, parser.receivedCrc() == parser.computedCrc());
        if (mode == DesFrameParser::Mode::kAnswer) {
          EXPECT_EQ(f.opcode, 0x00);
        }
        if (e == DesFrameParser::Event::kFrame) ++frames;
      }
      if (e == DesFrameParser::Event::kUnexpectedByte) {
        EXPECT_EQ(mode, DesFrameParser::Mode::kAnswer);
        EXPECT_NE(b, 0x00);
      }
    }
    // Random CRCs match about once in 65536 frames: garbage is essentially never accepted.
    EXPECT_LE(frames, 3);
  }
}

TEST(DesProtocol, OptionsDefaultsAndValidation)
{
  const DesProtocolOptions defaults;
  EXPECT_EQ(defaults.word_order, DesWordOrder::kLowFirst);
  EXPECT_EQ(defaults.rotor_position_param, 136);
  EXPECT_EQ(defaults.encoder_counter_param, 143);
  EXPECT_DOUBLE_EQ(defaults.ack_timeout_s, 0.05);
  EXPECT_NO_THROW(defaults.validate());
  EXPECT_DOUBLE_EQ(desCountsPerTurn(defaults, 500), 2000.0);

  DesProtocolOptions alt;
  alt.rotor_position_param = 135;
  alt.encoder_counter_param = 142;
  alt.word_order = DesWordOrder::kHighFirst;
  alt.encoder_counts_per_line = 1;
  EXPECT_NO_THROW(alt.validate());
  EXPECT_DOUBLE_EQ(desCountsPerTurn(alt, 500), 500.0);

  auto broken = [](auto change) {
    DesProtocolOptions o;
    change(o);
    return o;
  };
  EXPECT_THROW(broken([](auto& o) { o.ack_timeout_s = 0.0; }).validate(), ConfigError);
  EXPECT_THROW(broken([](auto& o) { o.ack_timeout_s = -1.0; }).validate(), ConfigError);
  EXPECT_THROW(broken([](auto& o) { o.ack_timeout_s = std::nan(""); }).validate(), ConfigError);
  EXPECT_THROW(broken([](auto& o) { o.ack_timeout_s = 60.0; }).validate(), ConfigError);
  EXPECT_THROW(broken([](auto& o) { o.encoder_counter_param = 136; }).validate(), ConfigError);
  EXPECT_THROW(broken([](auto& o) { o.rotor_position_param = 20; }).validate(), ConfigError);
  EXPECT_THROW(broken([](auto& o) { o.encoder_counts_per_line = 3; }).validate(), ConfigError);
  try {
    broken([](auto& o) { o.encoder_counter_param = 136; }).validate();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("136"), std::string::npos);
  }
}
