// The reader client against the simulated reader over a pseudo-terminal (two threads, as on
// the robot), plus a scripted single-threaded device for the cases a real device rarely shows.
#include "rfid_stereo_nav/core/drivers/rfid_reader.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/sim/rfid_reader_simulator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

using Bytes = std::vector<std::uint8_t>;

const std::string kA = "E2000000000000A1", kB = "E2000000000000B2", kC = "E2000000000000C3";

TagDescription chair()
{
  TagDescription d;
  d.kind = TagKind::kObstacle;
  d.object_class = ObjectClass::kChair;
  d.radius_m = 0.336;
  d.height_m = 0.85;
  d.label = "red chair";
  return d;
}

TagDescription landmark()
{
  TagDescription d;
  d.kind = TagKind::kLandmark;
  d.object_class = ObjectClass::kWallLandmark;
  d.world_x_m = 2.0;
  d.world_y_m = 1.165;
  d.node_id = 1;
  d.node_index = 1;
  d.label = "node 1 left";
  return d;
}

Bytes bytesOf(const std::array<std::uint8_t, kTagMemoryBytes>& a)
{
  return Bytes(a.begin(), a.end());
}

// A seen by antenna 0; B by both (no RSSI on antenna 0); C by antenna 1. Non-integer dBm
// values check the rounding to the wire's 1 dB.
std::vector<RfidSighting> scene(int antenna)
{
  if (antenna == 0) return {{kA, true, -50.0}, {kB, false, 0.0}};
  if (antenna == 1) return {{kB, true, -61.4}, {kC, true, -70.6}};
  return {};
}

class ReaderAgainstSimulator : public ::testing::Test
{
 protected:
  void start(const RfidReaderSimulatorParams& sim_params = {})
  {
    sim_ = std::make_unique<RfidReaderSimulator>(sim_params);
    sim_->setScene(scene);
    port_ = std::make_unique<SerialPort>(SerialConfig{pty_.path(), 115200});
    ASSERT_TRUE(port_->open());
    thread_ = std::thread([this] {
      while (!stop_) {
        if (sim_->serve(pty_.device(), 0.02) < 0) break;
      }
    });
  }

  void TearDown() override
  {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  // Generous timeouts: the machine may be loaded; only the silence test waits them out.
  static RfidReaderParams params()
  {
    RfidReaderParams p;
    p.antennas = {0, 1};
    p.cycle_timeout_s = 5.0;
    p.memory_timeout_s = 2.0;
    p.retries = 2;
    p.read_memory_on_first_sight = false;
    return p;
  }

  PseudoTerminal pty_;
  std::unique_ptr<RfidReaderSimulator> sim_;
  std::unique_ptr<SerialPort> port_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

void expectRead(const RfidTagRead& r, const std::string& id, int antenna, bool rssi_valid,
                double rssi_dbm)
{
  EXPECT_EQ(r.tag_id, id);
  EXPECT_EQ(r.antenna, antenna) << id;
  EXPECT_EQ(r.rssi_valid, rssi_valid) << id;
  EXPECT_DOUBLE_EQ(r.rssi_dbm, rssi_dbm) << id;
}

}  // namespace

TEST_F(ReaderAgainstSimulator, ACycleReportsEveryTagPerAntenna)
{
  start();
  RfidReader reader(*port_, params());
  const RfidInventoryResult r = reader.runInventory();
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.cycle.antennas, (std::vector<int>{0, 1}));
  ASSERT_EQ(r.cycle.reads.size(), 4u);
  expectRead(r.cycle.reads[0], kA, 0, true, -50.0);
  expectRead(r.cycle.reads[1], kB, 0, false, 0.0);
  expectRead(r.cycle.reads[2], kB, 1, true, -61.0);
  expectRead(r.cycle.reads[3], kC, 1, true, -71.0);
  for (const RfidTagRead& read : r.cycle.reads) EXPECT_TRUE(read.memory.empty());
  EXPECT_EQ(r.reports_received, 4);
  EXPECT_EQ(r.reports_announced, 4);
  EXPECT_GT(r.cycle.duration_s, 0.0);

  // Only antenna 1 this time, with an explicit timeout.
  const RfidInventoryResult one = reader.runInventory({1}, 5.0);
  ASSERT_TRUE(one.ok()) << one.detail;
  ASSERT_EQ(one.cycle.reads.size(), 2u);
  expectRead(one.cycle.reads[0], kB, 1, true, -61.0);
  expectRead(one.cycle.reads[1], kC, 1, true, -71.0);

  const RfidReaderCounters c = reader.counters();
  EXPECT_EQ(c.cycles, 2u);
  EXPECT_EQ(c.failed_cycles, 0u);
  EXPECT_EQ(c.crc_errors, 0u);
  EXPECT_EQ(c.ignored_frames, 0u);
  EXPECT_EQ(sim_->counters().inventories, 2u);
  EXPECT_EQ(sim_->counters().tag_reports, 6u);
}

TEST_F(ReaderAgainstSimulator, MemoryIsReadOnFirstSightOnly)
{
  start();
  const auto chair_memory = encodeTagMemory(chair());
  sim_->setTagMemory(kA, chair_memory);
  RfidReaderParams p = params();
  p.read_memory_on_first_sight = true;
  RfidReader reader(*port_, p);

  const RfidInventoryResult first = reader.runInventory();
  ASSERT_TRUE(first.ok()) << first.detail;
  ASSERT_EQ(first.cycle.reads.size(), 4u);
  EXPECT_EQ(first.cycle.reads[0].memory, bytesOf(chair_memory));
  // B and C were never written: blank memory, 72 zero bytes, on the first read of each only.
  EXPECT_EQ(first.cycle.reads[1].memory, Bytes(72, 0));
  EXPECT_TRUE(first.cycle.reads[2].memory.empty());
  EXPECT_EQ(first.cycle.reads[3].memory, Bytes(72, 0));
  TagDescription d;
  ASSERT_EQ(decodeTagMemory(first.cycle.reads[0].memory, d), TagMemoryStatus::kOk);
  EXPECT_EQ(d.label, "red chair");

  const RfidInventoryResult second = reader.runInventory();
  ASSERT_TRUE(second.ok()) << second.detail;
  for (const RfidTagRead& r : second.cycle.reads) EXPECT_TRUE(r.memory.empty()) << r.tag_id;
  EXPECT_EQ(reader.counters().memory_reads, 3u);
  EXPECT_EQ(sim_->counters().memory_reads, 3u);

  reader.forgetMemory();
  const RfidInventoryResult third = reader.runInventory();
  ASSERT_TRUE(third.ok()) << third.detail;
  EXPECT_EQ(third.cycle.reads[0].memory, bytesOf(chair_memory));
}

TEST_F(ReaderAgainstSimulator, MemoryAttachedToReportsNeedsNoSeparateRead)
{
  RfidReaderSimulatorParams sp;
  sp.report_memory_in_inventory = true;
  start(sp);
  const auto chair_memory = encodeTagMemory(chair());
  sim_->setTagMemory(kA, chair_memory);
  RfidReaderParams p = params();
  p.read_memory_on_first_sight = true;
  RfidReader reader(*port_, p);
  const RfidInventoryResult r = reader.runInventory();
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.cycle.reads[0].memory, bytesOf(chair_memory));
  EXPECT_EQ(r.cycle.reads[2].memory, Bytes(72, 0));
  EXPECT_EQ(sim_->counters().memory_reads, 0u);
  EXPECT_EQ(reader.counters().memory_reads, 0u);
}

TEST_F(ReaderAgainstSimulator, MemoryWriteThenReadBack)
{
  start();
  sim_->setTagMemory(kA, encodeTagMemory(chair()));
  RfidReader reader(*port_, params());
  const auto landmark_memory = encodeTagMemory(landmark());

  const RfidMemoryResult w = reader.writeMemory(kA, landmark_memory);
  ASSERT_TRUE(w.ok()) << w.detail;
  EXPECT_EQ(w.attempts, 1);
  ASSERT_TRUE(sim_->tagMemory(kA).has_value());
  EXPECT_EQ(*sim_->tagMemory(kA), landmark_memory);

  // Lower-case ids are the same tag.
  const RfidMemoryResult r = reader.readMemory("e2000000000000a1");
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.memory, bytesOf(landmark_memory));
  TagDescription d;
  ASSERT_EQ(decodeTagMemory(r.memory, d), TagMemoryStatus::kOk);
  EXPECT_EQ(d.kind, TagKind::kLandmark);
  EXPECT_EQ(d.node_index, 1);
  EXPECT_NEAR(d.world_y_m, 1.165, 1e-9);

  const RfidReaderCounters c = reader.counters();
  EXPECT_EQ(c.memory_writes, 1u);
  EXPECT_EQ(c.memory_reads, 1u);
  EXPECT_EQ(c.retries, 0u);
}

TEST_F(ReaderAgainstSimulator, UnknownTagFailsAfterTheBoundedRetries)
{
  start();
  RfidReader reader(*port_, params());
  const RfidMemoryResult r = reader.readMemory("0BADBEEF");
  EXPECT_EQ(r.failure, RfidFailure::kReaderError);
  EXPECT_EQ(r.status, static_cast<std::uint16_t>(RfidStatus::kTagNotFound));
  EXPECT_EQ(r.attempts, 3);  // 1 + retries
  EXPECT_NE(r.detail.find("tag not found"), std::string::npos) << r.detail;
  const RfidMemoryResult w = reader.writeMemory("0BADBEEF", encodeTagMemory(chair()));
  EXPECT_EQ(w.failure, RfidFailure::kReaderError);
  const RfidReaderCounters c = reader.counters();
  EXPECT_EQ(c.retries, 4u);
  EXPECT_EQ(c.reader_errors, 6u);
  EXPECT_EQ(c.memory_failures, 2u);
  EXPECT_EQ(sim_->counters().errors_sent, 6u);
}

TEST_F(ReaderAgainstSimulator, ADroppedReportMakesTheCycleIncomplete)
{
  start();
  RfidReader reader(*port_, params());
  sim_->dropNextTagReports(1);
  const RfidInventoryResult r = reader.runInventory();
  EXPECT_EQ(r.failure, RfidFailure::kIncompleteCycle);
  EXPECT_EQ(r.reports_received, 3);
  EXPECT_EQ(r.reports_announced, 4);
  EXPECT_TRUE(r.cycle.reads.empty());
  EXPECT_NE(r.detail.find("4"), std::string::npos) << r.detail;

  const RfidInventoryResult next = reader.runInventory();
  ASSERT_TRUE(next.ok()) << next.detail;
  EXPECT_EQ(next.cycle.reads.size(), 4u);
  const RfidReaderCounters c = reader.counters();
  EXPECT_EQ(c.incomplete_cycles, 1u);
  EXPECT_EQ(c.failed_cycles, 1u);
  EXPECT_EQ(c.cycles, 1u);
  EXPECT_EQ(sim_->counters().reports_dropped, 1u);
}

TEST_F(ReaderAgainstSimulator, ACorruptedChecksumIsCountedAndDetected)
{
  start();
  RfidReaderParams p = params();
  p.memory_timeout_s = 1.0;
  RfidReader reader(*port_, p);

  // The first tag report of the cycle goes out with a bad CRC: the cycle cannot be complete.
  sim_->corruptNextFrames(1);
  const RfidInventoryResult r = reader.runInventory();
  EXPECT_EQ(r.failure, RfidFailure::kIncompleteCycle);
  EXPECT_EQ(r.reports_received, 3);
  EXPECT_EQ(reader.counters().crc_errors, 1u);

  // A corrupted memory answer is retried (after the attempt's timeout) and then succeeds.
  sim_->setTagMemory(kC, encodeTagMemory(chair()));
  sim_->corruptNextFrames(1);
  const RfidMemoryResult m = reader.readMemory(kC);
  ASSERT_TRUE(m.ok()) << m.detail;
  EXPECT_EQ(m.attempts, 2);
  EXPECT_EQ(m.memory, bytesOf(encodeTagMemory(chair())));
  const RfidReaderCounters c = reader.counters();
  EXPECT_EQ(c.crc_errors, 2u);
  EXPECT_EQ(c.timeouts, 1u);
  EXPECT_EQ(c.retries, 1u);
  EXPECT_EQ(sim_->counters().frames_corrupted, 2u);
}

TEST_F(ReaderAgainstSimulator, GarbageOnTheLineIsSkipped)
{
  start();
  RfidReader reader(*port_, params());
  // Includes false starts: a 0xFF before an unknown opcode and one claiming an end of cycle.
  const Bytes garbage{0x00, 0xFF, 0x13, 0x37, 0xFF, 0x03, 0xA3, 0x5A};
  sim_->insertGarbage(garbage);
  const RfidInventoryResult r = reader.runInventory();
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.cycle.reads.size(), 4u);
  const RfidReaderCounters c = reader.counters();
  EXPECT_EQ(c.resyncs, 1u);
  EXPECT_EQ(c.discarded_bytes, garbage.size());
  EXPECT_EQ(sim_->counters().garbage_bytes, garbage.size());
}

TEST_F(ReaderAgainstSimulator, ASilentReaderTimesOutAndRecovers)
{
  start();
  RfidReader reader(*port_, params());
  sim_->setSilent(true);
  const auto t0 = std::chrono::steady_clock::now();
  const RfidInventoryResult r = reader.runInventory({0, 1}, 0.3);
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.failure, RfidFailure::kTimeout);
  EXPECT_GE(waited_s, 0.29);
  EXPECT_LT(waited_s, 10.0);
  EXPECT_EQ(reader.counters().timeouts, 1u);

  sim_->setSilent(false);
  const RfidInventoryResult next = reader.runInventory();
  ASSERT_TRUE(next.ok()) << next.detail;
  EXPECT_EQ(next.cycle.reads.size(), 4u);
  EXPECT_EQ(sim_->counters().ignored_silent, 1u);
}

TEST_F(ReaderAgainstSimulator, AnAntennaTheReaderLacksIsAReaderError)
{
  start();
  RfidReader reader(*port_, params());
  const RfidInventoryResult r = reader.runInventory({0, 5}, 5.0);
  EXPECT_EQ(r.failure, RfidFailure::kReaderError);
  EXPECT_EQ(r.status, static_cast<std::uint16_t>(RfidStatus::kBadRequest));
  EXPECT_EQ(reader.counters().reader_errors, 1u);
}

namespace
{

// A device played by a function, in the caller's thread: each request written is decoded and
// the function's bytes become readable at once. read() returns -1 once closed.
class ScriptedDevice : public ByteStream
{
 public:
  using Script = std::function<Bytes(const RfidMessage& request, int index)>;
  explicit ScriptedDevice(Script script) : script_(std::move(script)) {}

  bool write(const std::uint8_t* data, std::size_t size) override
  {
    std::vector<RfidMessage> requests;
    codec_.feed(data, size, requests);
    for (const RfidMessage& r : requests) {
      const Bytes answer = script_(r, count_++);
      pending_.insert(pending_.end(), answer.begin(), answer.end());
    }
    return true;
  }
  long read(std::uint8_t* data, std::size_t max, double timeout_s) override
  {
    if (closed_ && pending_.empty()) return -1;
    if (pending_.empty()) {
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(timeout_s, 0.005)));
      return 0;
    }
    const std::size_t n = std::min(max, pending_.size());
    std::copy(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n), data);
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    return static_cast<long>(n);
  }
  bool isOpen() const override { return true; }
  void discardInput() override { pending_.clear(); }
  void closeAfterPending() { closed_ = true; }

 private:
  Script script_;
  RsnV1Codec codec_;
  std::deque<std::uint8_t> pending_;
  int count_ = 0;
  bool closed_ = false;
};

Bytes encode(const RfidMessage& m)
{
  return RsnV1Codec().encode(m);
}

RfidMessage tagReport(std::uint8_t seq, int antenna, const std::string& id)
{
  RfidMessage m;
  m.type = RfidMessageType::kTagReport;
  m.seq = seq;
  m.antenna = antenna;
  m.tag_id = id;
  m.rssi_valid = true;
  m.rssi_dbm = -60;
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

Bytes operator+(Bytes a, const Bytes& b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST(RfidReaderScripted, LateAnswersToEarlierRequestsAreIgnored)
{
  ScriptedDevice device([](const RfidMessage& req, int) {
    // A stale report and end from an earlier cycle, then the real cycle.
    const std::uint8_t old = static_cast<std::uint8_t>(req.seq - 1);
    return encode(tagReport(old, 0, "0001")) + encode(cycleEnd(old, 7)) +
           encode(tagReport(req.seq, 0, "0002")) + encode(cycleEnd(req.seq, 1));
  });
  RfidReaderParams p;
  p.read_memory_on_first_sight = false;
  RfidReader reader(device, p);
  const RfidInventoryResult r = reader.runInventory();
  ASSERT_TRUE(r.ok()) << r.detail;
  ASSERT_EQ(r.cycle.reads.size(), 1u);
  EXPECT_EQ(r.cycle.reads[0].tag_id, "0002");
  EXPECT_EQ(reader.counters().ignored_frames, 2u);
}

TEST(RfidReaderScripted, AReportOfAnAntennaNotAskedForMakesTheCycleIncomplete)
{
  ScriptedDevice device([](const RfidMessage& req, int) {
    return encode(tagReport(req.seq, 0, "0001")) + encode(tagReport(req.seq, 3, "0002")) +
           encode(cycleEnd(req.seq, 2));
  });
  RfidReaderParams p;
  p.read_memory_on_first_sight = false;
  RfidReader reader(device, p);
  const RfidInventoryResult r = reader.runInventory();
  EXPECT_EQ(r.failure, RfidFailure::kIncompleteCycle);
  EXPECT_EQ(reader.counters().ignored_frames, 1u);
}

TEST(RfidReaderScripted, TheLateAnswerOfAnEarlierAttemptCompletesARetry)
{
  std::uint8_t first_seq = 0;
  ScriptedDevice device([&](const RfidMessage& req, int index) {
    if (index == 0) {
      first_seq = req.seq;
      return Bytes{};
    }
    RfidMessage m;
    m.type = RfidMessageType::kMemoryData;
    m.seq = first_seq;
    m.tag_id = req.tag_id;
    m.memory = Bytes(72, 0x42);
    return encode(m);
  });
  RfidReaderParams p;
  p.memory_timeout_s = 0.05;
  p.retries = 1;
  RfidReader reader(device, p);
  const RfidMemoryResult r = reader.readMemory("00AA");
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.attempts, 2);
  EXPECT_EQ(r.memory, Bytes(72, 0x42));
  EXPECT_EQ(reader.counters().timeouts, 1u);
}

TEST(RfidReaderScripted, AStreamThatClosesMidCycleIsReported)
{
  ScriptedDevice* self = nullptr;
  ScriptedDevice device([&](const RfidMessage& req, int) {
    self->closeAfterPending();
    return encode(tagReport(req.seq, 0, "0001"));
  });
  self = &device;
  RfidReader reader(device, RfidReaderParams{});
  const RfidInventoryResult r = reader.runInventory();
  EXPECT_EQ(r.failure, RfidFailure::kStreamClosed);
  EXPECT_EQ(reader.counters().stream_failures, 1u);
}

TEST(RfidReader, AClosedPortFailsAtOnce)
{
  SerialPort closed(SerialConfig{"/dev/does_not_exist", 38400});
  RfidReader reader(closed, RfidReaderParams{});
  EXPECT_EQ(reader.runInventory().failure, RfidFailure::kStreamClosed);
  const RfidMemoryResult m = reader.readMemory("01");
  EXPECT_EQ(m.failure, RfidFailure::kStreamClosed);
  EXPECT_EQ(m.attempts, 1);
  EXPECT_EQ(reader.counters().stream_failures, 2u);
  EXPECT_EQ(reader.counters().failed_cycles, 1u);
}

TEST(RfidReader, BadArgumentsThrow)
{
  SerialPort closed(SerialConfig{"/dev/does_not_exist", 38400});
  RfidReader reader(closed, RfidReaderParams{});
  EXPECT_THROW(reader.runInventory({}, 1.0), std::invalid_argument);
  EXPECT_THROW(reader.runInventory({0, 0}, 1.0), std::invalid_argument);
  EXPECT_THROW(reader.runInventory({0}, 0.0), std::invalid_argument);
  EXPECT_THROW(reader.readMemory("XYZ"), std::invalid_argument);
  EXPECT_THROW(reader.readMemory(""), std::invalid_argument);
}

TEST(RfidReader, ParamsValidateNamesTheField)
{
  auto errorOf = [](const RfidReaderParams& p) -> std::string {
    try {
      p.validate();
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(errorOf(RfidReaderParams{}), "");
  RfidReaderParams p;
  p.codec = "kenwood";
  const std::string codec_error = errorOf(p);
  EXPECT_NE(codec_error.find("'codec'"), std::string::npos) << codec_error;
  EXPECT_NE(codec_error.find("rsn_v1"), std::string::npos) << codec_error;
  p = RfidReaderParams{};
  p.antennas = {};
  EXPECT_NE(errorOf(p).find("'antennas'"), std::string::npos);
  p.antennas = {1, 2, 1};
  EXPECT_NE(errorOf(p).find("twice"), std::string::npos);
  p.antennas = {300};
  EXPECT_NE(errorOf(p).find("'antennas'"), std::string::npos);
  p = RfidReaderParams{};
  p.cycle_timeout_s = 0.0;
  EXPECT_NE(errorOf(p).find("'cycle_timeout_s'"), std::string::npos);
  p = RfidReaderParams{};
  p.memory_timeout_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf(p).find("'memory_timeout_s'"), std::string::npos);
  p = RfidReaderParams{};
  p.retries = -1;
  EXPECT_NE(errorOf(p).find("'retries'"), std::string::npos);
  p.retries = 11;
  EXPECT_NE(errorOf(p).find("'retries'"), std::string::npos);

  SerialPort closed(SerialConfig{"/dev/does_not_exist", 38400});
  RfidReaderParams bad;
  bad.codec = "nope";
  EXPECT_THROW((RfidReader{closed, bad}), ConfigError);
  RfidReaderSimulatorParams sim_bad;
  sim_bad.fitted_antennas = {};
  EXPECT_THROW(RfidReaderSimulator{sim_bad}, ConfigError);
}
