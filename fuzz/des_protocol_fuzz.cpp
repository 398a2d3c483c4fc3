// libFuzzer target for the Maxon DES codec (des_protocol.h) and the simulator's request state
// machine (des_simulator.h), all in memory.
//
// Input: byte 0 configures the run, the rest is the payload.
//   bit 0  32-bit word order high word first
//   bit 1  the simulator drops every 5th byte it receives
//   bit 2  the simulator drops every 3rd byte it sends
//   bit 3  the next answer goes out with a wrong CRC
//   bit 4  structured mode: the payload is a list of commands, each
//          [opcode][n: low 2 bits + 1 words][n words, low byte first], which the harness frames
//          with a correct CRC and runs through the whole handshake as the host would; without
//          bits 1, 2, 3, 5 and 6 it checks every reply against the protocol exactly
//   bit 5  the simulator is silent (unplugged)
//   bit 6  a payload byte 0xEE stands for a 1 s pause before the next byte (raw mode)
//   bit 7  advance the physics after every byte / command, not every 16th
// Raw mode feeds the payload to both frame parsers, to the one-shot decoder and to the
// simulator as if it came from the host.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "rfid_stereo_nav/core/drivers/des_protocol.h"
#include "rfid_stereo_nav/core/sim/des_simulator.h"

using namespace rfid_stereo_nav::core;

#define DES_FUZZ_CHECK(condition)                                                               \
  do {                                                                                          \
    if (!(condition)) {                                                                         \
      std::fprintf(stderr, "invariant violated: %s (%s:%d)\n", #condition, __FILE__, __LINE__); \
      std::abort();                                                                             \
    }                                                                                           \
  } while (0)

namespace
{

using Bytes = std::vector<std::uint8_t>;

constexpr std::uint8_t kHighFirst = 0x01;
constexpr std::uint8_t kDropRx = 0x02;
constexpr std::uint8_t kDropTx = 0x04;
constexpr std::uint8_t kCorrupt = 0x08;
constexpr std::uint8_t kStructured = 0x10;
constexpr std::uint8_t kSilent = 0x20;
constexpr std::uint8_t kPauses = 0x40;
constexpr std::uint8_t kStepOften = 0x80;

void checkParser(DesFrameParser::Mode mode, const std::uint8_t* data, std::size_t size)
{
  DesFrameParser parser(mode);
  Bytes frame_bytes;  // bytes since the last opcode
  for (std::size_t i = 0; i < size; ++i) {
    const std::uint8_t b = data[i];
    const bool was_idle = parser.idle();
    const DesFrameParser::Event e = parser.feed(b);
    if (e == DesFrameParser::Event::kOpCode) {
      DES_FUZZ_CHECK(was_idle);
      DES_FUZZ_CHECK(parser.frame().opcode == b);
      frame_bytes.assign(1, b);
      continue;
    }
    if (e == DesFrameParser::Event::kUnexpectedByte) {
      DES_FUZZ_CHECK(mode == DesFrameParser::Mode::kAnswer);
      DES_FUZZ_CHECK(was_idle && parser.idle());
      DES_FUZZ_CHECK(b != kDesAnswerOpCode);
      continue;
    }
    DES_FUZZ_CHECK(!was_idle);
    frame_bytes.push_back(b);
    DES_FUZZ_CHECK(frame_bytes.size() <= kDesMaxFrameBytes);
    if (e == DesFrameParser::Event::kNone) {
      DES_FUZZ_CHECK(!parser.idle());
      continue;
    }
    const DesFrame& f = parser.frame();
    DES_FUZZ_CHECK(parser.idle());
    DES_FUZZ_CHECK(!f.words.empty() && f.words.size() <= kDesMaxWords);
    DES_FUZZ_CHECK(frame_bytes.size() == 4 + 2 * f.words.size());
    DES_FUZZ_CHECK(parser.computedCrc() == desFrameCrc(f));
    DES_FUZZ_CHECK((e == DesFrameParser::Event::kFrame) ==
                   (parser.receivedCrc() == parser.computedCrc()));
    if (mode == DesFrameParser::Mode::kAnswer) DES_FUZZ_CHECK(f.opcode == kDesAnswerOpCode);
    if (e == DesFrameParser::Event::kFrame) DES_FUZZ_CHECK(encodeDesFrame(f) == frame_bytes);
    frame_bytes.clear();
  }
}

void checkOneShot(const std::uint8_t* data, std::size_t size)
{
  DesFrame frame;
  if (decodeDesFrame(data, size, frame) == DesDecodeStatus::kOk) {
    DES_FUZZ_CHECK(encodeDesFrame(frame) == Bytes(data, data + size));
    // The typed decoders must not read past the words a frame has.
    decodeDesWordAnswer(frame);
    decodeDesValue32Answer(frame, DesWordOrder::kLowFirst);
    decodeDesVersionAnswer(frame);
    decodeDesVelocityAnswer(frame);
    decodeDesCurrentAnswer(frame);
    desAnswerWords(frame);
    DES_FUZZ_CHECK(!describeDesErrors(frame.words[0]).empty());
    DES_FUZZ_CHECK(!describeDesStatus(frame.words[0]).empty());
  }
}

void checkSimulatorState(const DesSimulator& sim)
{
  const DesStatus st = sim.status();
  DES_FUZZ_CHECK(st.error == (sim.errorWord() != 0));
  DES_FUZZ_CHECK(st.enabled == sim.enabled());
  DES_FUZZ_CHECK(st.braking == sim.braking());
  DES_FUZZ_CHECK(std::isfinite(sim.actualRpm()));
  const double max_rpm = static_cast<double>(sim.param(DesParam::kMaxSpeed));
  DES_FUZZ_CHECK(std::abs(sim.setpointRpm()) <= max_rpm);
}

// The host's side of the link: 1 ms per byte, optional pauses.
class Host
{
 public:
  explicit Host(DesSimulator& sim) : sim_(sim) {}
  Bytes send(const Bytes& bytes)
  {
    Bytes out;
    for (std::uint8_t b : bytes) {
      t_s_ += 0.001;
      const Bytes r = sim_.feed(b, t_s_);
      // One byte never triggers more than an acknowledge plus the longest answer (4 words).
      DES_FUZZ_CHECK(r.size() <= 2 + 1 + 2 * 4 + 2);
      out.insert(out.end(), r.begin(), r.end());
    }
    return out;
  }
  void pause(double s) { t_s_ += s; }

 private:
  DesSimulator& sim_;
  double t_s_ = 0.0;
};

void runRaw(std::uint8_t config, DesSimulator& sim, const std::uint8_t* data, std::size_t size)
{
  Host host(sim);
  for (std::size_t i = 0; i < size; ++i) {
    if ((config & kPauses) && data[i] == 0xEE) host.pause(1.0);
    const Bytes out = host.send(Bytes{data[i]});
    if (config & kSilent) DES_FUZZ_CHECK(out.empty());
    if ((config & kStepOften) || i % 16 == 15) sim.step(0.01);
    checkSimulatorState(sim);
  }
}

void runStructured(std::uint8_t config, DesSimulator& sim, const std::uint8_t* data,
                   std::size_t size)
{
  const bool exact = !(config & (kDropRx | kDropTx | kCorrupt | kSilent | kPauses));
  Host host(sim);
  std::size_t pos = 0;
  int commands = 0;
  while (pos + 2 <= size) {
    DesFrame request;
    request.opcode = data[pos++];
    const std::size_t n = (data[pos++] & 0x03u) + 1;
    if (pos + 2 * n > size) break;
    for (std::size_t k = 0; k < n; ++k, pos += 2) {
      request.words.push_back(static_cast<std::uint16_t>(data[pos] | (data[pos + 1] << 8)));
    }
    // The physics would not stop while the link is busy: a gap between commands.
    host.pause(0.1);
    const Bytes ack1 = host.send(Bytes{request.opcode});
    if (exact) {
      DES_FUZZ_CHECK(ack1 == Bytes{isKnownDesOpCode(request.opcode) ? kDesAck : kDesNak});
    }
    if (ack1 != Bytes{kDesAck}) continue;
    const Bytes ack2 = host.send(encodeDesFrameBody(request));
    const std::size_t answer_words = desAnswerWords(request);
    if (exact) {
      if (!desRequestWellFormed(request)) {
        DES_FUZZ_CHECK(ack2 == Bytes{kDesNak});
      } else if (answer_words == 0) {
        DES_FUZZ_CHECK(ack2 == Bytes{kDesAck});
      } else {
        DES_FUZZ_CHECK(ack2 == (Bytes{kDesAck, kDesAnswerOpCode}));
      }
    }
    if (ack2 == (Bytes{kDesAck, kDesAnswerOpCode})) {
      Bytes answer{kDesAnswerOpCode};
      const Bytes body = host.send(Bytes{kDesAck});
      answer.insert(answer.end(), body.begin(), body.end());
      DesFrame frame;
      const DesDecodeStatus status = decodeDesFrame(answer.data(), answer.size(), frame);
      if (exact) {
        DES_FUZZ_CHECK(status == DesDecodeStatus::kOk);
        DES_FUZZ_CHECK(frame.words.size() == answer_words);
      }
      const Bytes after = host.send(Bytes{kDesAck});
      if (exact) DES_FUZZ_CHECK(after.empty());
    }
    sim.step((config & kStepOften) ? 0.05 : (++commands % 4 == 0 ? 0.2 : 0.0));
    checkSimulatorState(sim);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0) return 0;
  const std::uint8_t config = data[0];
  const std::uint8_t* payload = data + 1;
  const std::size_t n = size - 1;

  checkParser(DesFrameParser::Mode::kAnswer, payload, n);
  checkParser(DesFrameParser::Mode::kRequest, payload, n);
  checkOneShot(payload, n);

  DesSimulatorConfig sc;
  sc.protocol.word_order =
      (config & kHighFirst) ? DesWordOrder::kHighFirst : DesWordOrder::kLowFirst;
  DesSimulator sim(sc);
  if (config & kDropRx) sim.setDropEveryNthRxByte(5);
  if (config & kDropTx) sim.setDropEveryNthTxByte(3);
  if (config & kCorrupt) sim.corruptNextAnswerCrc();
  if (config & kSilent) sim.setSilent(true);
  if (config & kStructured) {
    runStructured(config, sim, payload, n);
  } else {
    runRaw(config, sim, payload, n);
  }
  return 0;
}
