#include "rfid_stereo_nav/core/drivers/des_amplifier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <memory>
#include <thread>
#include <vector>

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/drivers/serial_port.h"
#include "rfid_stereo_nav/core/sim/des_simulator.h"

using namespace rfid_stereo_nav::core;

namespace
{

using Bytes = std::vector<std::uint8_t>;
constexpr std::uint8_t kO = 0x4F;  // 'O'
constexpr std::uint8_t kF = 0x46;  // 'F'

// Runs DesSimulator::serve() on the device side of a pseudo-terminal until destroyed.
class SimulatorThread
{
 public:
  SimulatorThread(DesSimulator& sim, PseudoTerminal& pty)
      : thread_([this, &sim, &pty] {
          while (!stop_) sim.serve(pty.device(), 0.01);
        })
  {}
  ~SimulatorThread()
  {
    stop_ = true;
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Forwards to another stream and flips every bit of the n-th byte written from now on.
class CorruptingStream : public ByteStream
{
 public:
  explicit CorruptingStream(ByteStream& inner) : inner_(inner) {}
  void corruptWrittenByte(std::size_t n)
  {
    written_ = 0;
    target_ = n;
  }
  bool write(const std::uint8_t* data, std::size_t size) override
  {
    Bytes copy(data, data + size);
    for (auto& b : copy) {
      if (++written_ == target_) b = static_cast<std::uint8_t>(~b);
    }
    return inner_.write(copy.data(), copy.size());
  }
  long read(std::uint8_t* data, std::size_t max, double timeout_s) override
  {
    return inner_.read(data, max, timeout_s);
  }
  bool isOpen() const override { return inner_.isOpen(); }
  void discardInput() override { inner_.discardInput(); }

 private:
  ByteStream& inner_;
  std::size_t written_ = 0;
  std::size_t target_ = 0;
};

// Plays back a fixed script of amplifier bytes (one per read) and records what the host wrote.
// @p stale bytes are waiting before the script and are what discardInput() drops; the script
// itself stands for bytes that arrive after the discard.
class ScriptedStream : public ByteStream
{
 public:
  explicit ScriptedStream(Bytes script, Bytes stale = {})
      : stale_(stale.begin(), stale.end()), script_(script.begin(), script.end())
  {}
  bool write(const std::uint8_t* data, std::size_t size) override
  {
    written.insert(written.end(), data, data + size);
    return true;
  }
  long read(std::uint8_t* data, std::size_t max, double timeout_s) override
  {
    if (max == 0) return 0;
    std::deque<std::uint8_t>& from = stale_.empty() ? script_ : stale_;
    if (from.empty()) {
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(timeout_s, 0.005)));
      return 0;
    }
    data[0] = from.front();
    from.pop_front();
    return 1;
  }
  bool isOpen() const override { return true; }
  void discardInput() override { stale_.clear(); }

  Bytes written;

 private:
  std::deque<std::uint8_t> stale_;
  std::deque<std::uint8_t> script_;
};

class ClosedStream : public ByteStream
{
 public:
  bool write(const std::uint8_t*, std::size_t) override { return false; }
  long read(std::uint8_t*, std::size_t, double) override { return -1; }
  bool isOpen() const override { return false; }
  void discardInput() override {}
};

Bytes concat(std::initializer_list<Bytes> parts)
{
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// Generous: the machine is shared; these only cost time when a byte is really lost.
DesAmplifierConfig clientConfig(double ack_timeout_s = 1.5, int max_retries = 3)
{
  DesAmplifierConfig c;
  c.protocol.ack_timeout_s = ack_timeout_s;
  c.max_retries = max_retries;
  return c;
}

DesSimulatorConfig simConfig()
{
  DesSimulatorConfig c;
  // Below the client's acknowledge timeout so a retry after a lost byte resynchronises.
  c.inter_byte_timeout_s = 0.4;
  return c;
}

// Every lost byte costs one acknowledge timeout, so the drop tests use shorter (still generous)
// timeouts, with the simulator's inter-byte timeout well below the client's.
DesSimulatorConfig dropSimConfig()
{
  DesSimulatorConfig c;
  c.inter_byte_timeout_s = 0.2;
  return c;
}

class DesAmplifierTest : public ::testing::Test
{
 protected:
  DesAmplifierTest() : port_(SerialConfig{pty_.path(), 38400}) {}

  void SetUp() override { ASSERT_TRUE(port_.open()); }

  void startSimulator(DesSimulatorConfig config = simConfig())
  {
    sim_ = std::make_unique<DesSimulator>(config);
    thread_ = std::make_unique<SimulatorThread>(*sim_, pty_);
  }

  PseudoTerminal pty_;
  SerialPort port_;
  std::unique_ptr<DesSimulator> sim_;
  std::unique_ptr<SimulatorThread> thread_;  // after sim_: stopped before sim_ goes
};

}  // namespace

TEST(DesAmplifierScripted, ReadStatusIsByteExact)
{
  // PROTOCOLS.md vectors: the host sends 01 | 00 00 00 B4 76; the answer 00 | 00 00 04 C4 CC.
  ScriptedStream s({kO, kO, 0x00, 0x00, 0x00, 0x04, 0xC4, 0xCC});
  DesAmplifier amp(s, clientConfig(0.2, 0));
  const DesReply<DesStatus> st = amp.readStatus();
  ASSERT_EQ(st.result, DesResult::kOk);
  EXPECT_EQ(st.value.raw, 0x0400);
  EXPECT_TRUE(st.value.enabled);
  EXPECT_EQ(s.written, (Bytes{0x01, 0x00, 0x00, 0x00, 0xB4, 0x76, kO, kO}));
}

TEST(DesAmplifierScripted, SetVelocityIsByteExact)
{
  ScriptedStream s({kO, kO});
  DesAmplifier amp(s, clientConfig(0.2, 0));
  EXPECT_EQ(amp.setVelocityRpm(-1000), DesResult::kOk);
  EXPECT_EQ(s.written, (Bytes{0x21, 0x00, 0x18, 0xFC, 0x6F, 0x84}));
}

TEST(DesAmplifierScripted, ReadVelocityIsByteExact)
{
  ScriptedStream s({kO, kO, 0x00, 0x01, 0xE8, 0x03, 0xE8, 0x03, 0x68, 0x11});
  DesAmplifier amp(s, clientConfig(0.2, 0));
  const DesReply<DesVelocity> v = amp.readVelocity(DesSampling::kMean);
  ASSERT_EQ(v.result, DesResult::kOk);
  EXPECT_EQ(v.value.actual_rpm, 1000);
  EXPECT_EQ(v.value.setpoint_rpm, 1000);
  EXPECT_EQ(s.written, (Bytes{0x28, 0x00, 0x00, 0x00, 0x8D, 0xB2, kO, kO}));
}

TEST(DesAmplifierScripted, StaleInputIsDiscardedBeforeACommand)
{
  // A late 'F' and half an old answer are waiting; read as acknowledges they would fail it.
  ScriptedStream s({kO, kO}, {kF, 0x00, 0x00});
  DesAmplifier amp(s, clientConfig(0.2, 0));
  EXPECT_EQ(amp.enable(true), DesResult::kOk);
  EXPECT_EQ(s.written, (Bytes{0x05, 0x00, 0x01, 0x00, 0x64, 0xAC}));
  EXPECT_EQ(amp.counters().naks, 0u);
}

TEST(DesAmplifierScripted, GivesUpOnAnAnswerThatStaysCorrupted)
{
  const Bytes bad{0x00, 0x00, 0x04, 0xC4, 0xCD};  // CRC high byte off by one
  ScriptedStream s(concat({{kO, kO, 0x00}, bad, {0x00}, bad, {0x00}, bad}));
  DesAmplifierConfig c = clientConfig(0.2, 0);
  c.max_answer_repeats = 2;
  DesAmplifier amp(s, c);
  EXPECT_EQ(amp.readStatus().result, DesResult::kCrcError);
  // 'O' to each answer opcode, 'F' twice asking for repeats, then 'O' to end the exchange.
  EXPECT_EQ(s.written, concat({{0x01, 0x00, 0x00, 0x00, 0xB4, 0x76}, {kO, kF, kO, kF, kO, kO}}));
  EXPECT_EQ(amp.counters().crc_errors, 3u);
  EXPECT_EQ(amp.counters().retries, 2u);
}

TEST(DesAmplifierScripted, UnexpectedBytesAreProtocolErrors)
{
  ScriptedStream garbage({'X', 'X', 'X'});
  DesAmplifier amp(garbage, clientConfig(0.2, 2));
  EXPECT_EQ(amp.clearError(), DesResult::kProtocolError);
  EXPECT_EQ(amp.counters().protocol_errors, 3u);
  EXPECT_EQ(amp.counters().retries, 2u);

  // A two-word answer to ReadSysStatus: intact, acknowledged, but wrong.
  ScriptedStream wrong({kO, kO, 0x00, 0x01, 0xE8, 0x03, 0xE8, 0x03, 0x68, 0x11});
  DesAmplifier amp2(wrong, clientConfig(0.2, 0));
  EXPECT_EQ(amp2.readStatus().result, DesResult::kProtocolError);
  EXPECT_EQ(wrong.written.back(), kO);
}

TEST(DesAmplifierScripted, NakAtTheOpCodeIsReported)
{
  ScriptedStream s({kF, kF});
  DesAmplifier amp(s, clientConfig(0.2, 1));
  EXPECT_EQ(amp.readStatus().result, DesResult::kNak);
  EXPECT_EQ(amp.counters().naks, 2u);
  EXPECT_EQ(s.written, (Bytes{0x01, 0x01}));  // the opcode twice, no data after an 'F'
}

TEST(DesAmplifierScripted, ClosedStream)
{
  ClosedStream s;
  DesAmplifier amp(s, clientConfig(0.2, 3));
  EXPECT_EQ(amp.readStatus().result, DesResult::kStreamClosed);
  EXPECT_EQ(amp.enable(true), DesResult::kStreamClosed);
  EXPECT_EQ(amp.counters().commands, 2u);
  EXPECT_EQ(amp.counters().retries, 0u);
  EXPECT_STREQ(toString(DesResult::kStreamClosed), "stream closed");
}

TEST(DesAmplifierScripted, RejectsBadConfig)
{
  ScriptedStream s({});
  DesAmplifierConfig c;
  c.max_retries = -1;
  EXPECT_THROW(DesAmplifier(s, c), ConfigError);
  c = DesAmplifierConfig{};
  c.protocol.ack_timeout_s = 0.0;
  EXPECT_THROW(DesAmplifier(s, c), ConfigError);

  DesAmplifier amp(s, clientConfig(0.2, 0));
  DesStartupConfig bad;
  bad.max_continuous_current_ma = 6000;
  bad.peak_current_ma = 5000;
  EXPECT_THROW(amp.startup(bad), ConfigError);
  bad = DesStartupConfig{};
  bad.sys_config_bits = 0;
  EXPECT_THROW(amp.startup(bad), ConfigError);
  bad = DesStartupConfig{};
  bad.encoder_lines_per_turn = 0;
  EXPECT_THROW(amp.startup(bad), ConfigError);
  bad = DesStartupConfig{};
  bad.ready_timeout_s = 0.0;
  EXPECT_THROW(amp.startup(bad), ConfigError);
  EXPECT_TRUE(s.written.empty());  // nothing was sent for a bad configuration
}

TEST_F(DesAmplifierTest, EveryCommand)
{
  DesSimulatorConfig sc = simConfig();
  sc.version = DesVersion{0x2101, 0x6102, 0x0003, 0x0104};
  startSimulator(sc);
  DesAmplifier amp(port_, clientConfig());

  const DesReply<DesVersion> ver = amp.readVersion();
  ASSERT_EQ(ver.result, DesResult::kOk);
  EXPECT_EQ(ver.value.software, 0x2101);
  EXPECT_EQ(ver.value.hardware, 0x6102);
  EXPECT_EQ(ver.value.application_number, 0x0003);
  EXPECT_EQ(ver.value.application_version, 0x0104);

  DesReply<DesStatus> st = amp.readStatus();
  ASSERT_EQ(st.result, DesResult::kOk);
  EXPECT_TRUE(st.value.hall_found);
  EXPECT_FALSE(st.value.enabled);

  ASSERT_EQ(amp.setParam16(DesParam::kSysConfig, DesParam::kSysConfigEnableBySoftware),
            DesResult::kOk);
  EXPECT_EQ(sim_->param(DesParam::kSysConfig), 0x1000u);
  EXPECT_EQ(amp.readParam16(DesParam::kSysConfig).value, 0x1000);

  ASSERT_EQ(amp.enable(true), DesResult::kOk);
  EXPECT_TRUE(sim_->enabled());
  EXPECT_TRUE(amp.readStatus().value.enabled);

  ASSERT_EQ(amp.setParam32(143, 0x12345678u), DesResult::kOk);
  EXPECT_EQ(sim_->encoderCounter(), 0x12345678u);
  EXPECT_EQ(amp.readParam32(143).value, 0x12345678u);
  EXPECT_EQ(amp.readEncoderCounts().value, 0x12345678);
  EXPECT_EQ(amp.readRotorPosition().value, 0x12345678);

  ASSERT_EQ(amp.setVelocityRpm(1500), DesResult::kOk);
  EXPECT_EQ(sim_->setpointRpm(), 1500.0);
  sim_->step(10.0);
  DesReply<DesVelocity> vel = amp.readVelocity();
  ASSERT_EQ(vel.result, DesResult::kOk);
  EXPECT_EQ(vel.value.actual_rpm, 1500);
  EXPECT_EQ(vel.value.setpoint_rpm, 1500);
  vel = amp.readVelocity(DesSampling::kRealTime);
  EXPECT_EQ(vel.value.actual_rpm, 1500);

  ASSERT_EQ(amp.setCurrentMa(-700), DesResult::kOk);
  const DesReply<DesCurrent> cur = amp.readCurrent();
  ASSERT_EQ(cur.result, DesResult::kOk);
  EXPECT_EQ(cur.value.actual_ma, -700);
  EXPECT_EQ(cur.value.setpoint_ma, -700);

  ASSERT_EQ(amp.stopMotion(), DesResult::kOk);
  EXPECT_TRUE(sim_->braking());
  EXPECT_TRUE(amp.readStatus().value.braking);

  sim_->injectOverCurrent();
  const DesReply<DesErrors> err = amp.readError();
  ASSERT_EQ(err.result, DesResult::kOk);
  EXPECT_TRUE(err.value.over_current);
  EXPECT_TRUE(amp.readStatus().value.error);
  ASSERT_EQ(amp.clearError(), DesResult::kOk);
  EXPECT_EQ(sim_->errorWord(), 0);

  ASSERT_EQ(amp.saveParams(), DesResult::kOk);
  EXPECT_EQ(sim_->eepromParam(DesParam::kSysConfig), 0x1000u);
  const std::uint32_t saved_speed = sim_->eepromParam(DesParam::kMaxSpeed);
  ASSERT_EQ(amp.setParam16(DesParam::kMaxSpeed, 1234), DesResult::kOk);
  EXPECT_EQ(sim_->param(DesParam::kMaxSpeed), 1234u);
  ASSERT_EQ(amp.resetParams(), DesResult::kOk);
  EXPECT_EQ(sim_->param(DesParam::kMaxSpeed), saved_speed);

  ASSERT_EQ(amp.reset(), DesResult::kOk);
  EXPECT_FALSE(sim_->enabled());

  const DesCounters& c = amp.counters();
  EXPECT_EQ(c.commands, 24u);
  EXPECT_EQ(c.timeouts, 0u);
  EXPECT_EQ(c.naks, 0u);
  EXPECT_EQ(c.crc_errors, 0u);
  EXPECT_EQ(c.retries, 0u);
  amp.resetCounters();
  EXPECT_EQ(amp.counters().commands, 0u);
}

TEST_F(DesAmplifierTest, EncoderCountsInBothWordOrders)
{
  for (DesWordOrder order : {DesWordOrder::kLowFirst, DesWordOrder::kHighFirst}) {
    thread_.reset();
    DesSimulatorConfig sc = simConfig();
    sc.protocol.word_order = order;
    startSimulator(sc);
    DesAmplifierConfig cc = clientConfig();
    cc.protocol.word_order = order;
    DesAmplifier amp(port_, cc);
    sim_->setEncoderCounter(0xFFFFFF00u);
    const DesReply<std::int32_t> counts = amp.readEncoderCounts();
    ASSERT_EQ(counts.result, DesResult::kOk);
    EXPECT_EQ(counts.value, -256);
    ASSERT_EQ(amp.setParam32(143, 0x00030004u), DesResult::kOk);
    EXPECT_EQ(sim_->encoderCounter(), 0x00030004u);
  }
}

TEST_F(DesAmplifierTest, MismatchedWordOrderSwapsTheWords)
{
  startSimulator();  // low word first
  DesAmplifierConfig cc = clientConfig();
  cc.protocol.word_order = DesWordOrder::kHighFirst;
  DesAmplifier amp(port_, cc);
  sim_->setEncoderCounter(0x00010002u);
  EXPECT_EQ(amp.readParam32(143).value, 0x00020001u);
}

TEST_F(DesAmplifierTest, AlternativePositionParameters)
{
  DesSimulatorConfig sc = simConfig();
  sc.protocol.rotor_position_param = 135;
  sc.protocol.encoder_counter_param = 142;
  startSimulator(sc);
  DesAmplifierConfig cc = clientConfig();
  cc.protocol.rotor_position_param = 135;
  cc.protocol.encoder_counter_param = 142;
  DesAmplifier amp(port_, cc);
  sim_->setEncoderCounter(4242);
  EXPECT_EQ(amp.readEncoderCounts().value, 4242);
  EXPECT_EQ(amp.readRotorPosition().value, 4242);
}

TEST_F(DesAmplifierTest, StartupReleasesTheBrakeClearsTheErrorAndEnables)
{
  startSimulator();
  sim_->setBraking(true);
  sim_->injectUnderVoltage();
  sim_->setParam(DesParam::kSysConfig, 0);
  DesAmplifier amp(port_, clientConfig());
  DesStartupConfig sc;
  sc.encoder_lines_per_turn = 1024;
  sc.max_speed_rpm = 6000;
  sc.acceleration_rpm_per_s = 3000;
  sc.peak_current_ma = 9000;
  sc.max_continuous_current_ma = 4000;
  sc.speed_p_gain_raw = 321;
  sc.speed_i_gain_raw = 123;
  sc.ready_timeout_s = 10.0;  // generous; it returns as soon as the amplifier is ready
  const DesStartupReport r = amp.startup(sc);
  EXPECT_TRUE(r.ready) << r.message;
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.result, DesResult::kOk);
  EXPECT_EQ(r.errors_seen, DesErrorBit::kSupplyVoltageLow);
  EXPECT_EQ(r.brake_releases, 1);
  EXPECT_GE(r.enables, 1);
  EXPECT_TRUE(r.last_status.enabled);
  EXPECT_NE(r.message.find("supply voltage too low"), std::string::npos) << r.message;

  EXPECT_TRUE(sim_->enabled());
  EXPECT_FALSE(sim_->braking());
  EXPECT_EQ(sim_->errorWord(), 0);
  EXPECT_EQ(sim_->executedCount(DesOpCode::kStopMotion), 1u);
  EXPECT_EQ(sim_->executedCount(DesOpCode::kClearError), 1u);
  EXPECT_EQ(sim_->param(DesParam::kSysConfig), 0x1000u);
  EXPECT_EQ(sim_->param(DesParam::kEncoderResolution), 1024u);
  EXPECT_EQ(sim_->param(DesParam::kMaxSpeed), 6000u);
  EXPECT_EQ(sim_->param(DesParam::kAcceleration), 3000u);
  EXPECT_EQ(sim_->param(DesParam::kPeakCurrent), 9000u);
  EXPECT_EQ(sim_->param(DesParam::kMaxContinuousCurrent), 4000u);
  EXPECT_EQ(sim_->param(DesParam::kSpeedPGain), 321u);
  EXPECT_EQ(sim_->param(DesParam::kSpeedIGain), 123u);
  EXPECT_EQ(sim_->setpointRpm(), 0.0);
}

TEST_F(DesAmplifierTest, StartupLeavesAReleasedBrakeAlone)
{
  startSimulator();
  DesAmplifier amp(port_, clientConfig());
  DesStartupConfig sc;
  sc.ready_timeout_s = 10.0;
  const DesStartupReport r = amp.startup(sc);
  EXPECT_TRUE(r.ready) << r.message;
  EXPECT_EQ(r.brake_releases, 0);
  EXPECT_EQ(r.errors_seen, 0);
  EXPECT_EQ(sim_->executedCount(DesOpCode::kStopMotion), 0u);
  EXPECT_EQ(sim_->executedCount(DesOpCode::kClearError), 0u);
  EXPECT_FALSE(sim_->braking());
}

TEST_F(DesAmplifierTest, StartupGivesUpOnAPersistentFault)
{
  startSimulator();
  sim_->injectOverCurrent(true);
  DesAmplifier amp(port_, clientConfig());
  DesStartupConfig sc;
  sc.ready_timeout_s = 0.5;
  sc.poll_period_s = 0.1;
  const auto t0 = std::chrono::steady_clock::now();
  const DesStartupReport r = amp.startup(sc);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(30));
  EXPECT_FALSE(r.ready);
  EXPECT_TRUE(r.last_status.error);
  EXPECT_NE(r.message.find("over-current"), std::string::npos) << r.message;
  EXPECT_GE(sim_->executedCount(DesOpCode::kClearError), 1u);
  EXPECT_EQ(sim_->errorWord(), DesErrorBit::kOverCurrent);
}

TEST_F(DesAmplifierTest, StartupReportsAParameterWriteThatTimesOut)
{
  startSimulator();
  sim_->setSilent(true);
  DesAmplifier amp(port_, clientConfig(0.2, 1));
  const DesStartupReport r = amp.startup(DesStartupConfig{});
  EXPECT_FALSE(r.ready);
  EXPECT_EQ(r.result, DesResult::kTimeout);
  EXPECT_NE(r.message.find("parameter 1 (SysConfig)"), std::string::npos) << r.message;
}

TEST_F(DesAmplifierTest, ShutdownStopsBrakesAndDisables)
{
  startSimulator();
  DesAmplifier amp(port_, clientConfig());
  DesStartupConfig sc;
  sc.ready_timeout_s = 10.0;
  ASSERT_TRUE(amp.startup(sc).ready);
  ASSERT_EQ(amp.setVelocityRpm(800), DesResult::kOk);
  sim_->step(5.0);
  ASSERT_NEAR(sim_->actualRpm(), 800.0, 1e-6);
  EXPECT_EQ(amp.shutdown(), DesResult::kOk);
  EXPECT_EQ(sim_->setpointRpm(), 0.0);
  EXPECT_TRUE(sim_->braking());
  EXPECT_FALSE(sim_->enabled());
  EXPECT_EQ(sim_->executedCount(DesOpCode::kStopMotion), 1u);
  sim_->step(5.0);
  EXPECT_NEAR(sim_->actualRpm(), 0.0, 1e-6);
}

TEST_F(DesAmplifierTest, ShutdownDoesNotReleaseAnEngagedBrake)
{
  startSimulator();
  sim_->setParam(DesParam::kSysConfig, DesParam::kSysConfigEnableBySoftware);
  sim_->setBraking(true);
  DesAmplifier amp(port_, clientConfig());
  ASSERT_EQ(amp.enable(true), DesResult::kOk);
  EXPECT_EQ(amp.shutdown(), DesResult::kOk);
  EXPECT_TRUE(sim_->braking());
  EXPECT_EQ(sim_->executedCount(DesOpCode::kStopMotion), 0u);
  EXPECT_FALSE(sim_->enabled());
}

TEST_F(DesAmplifierTest, NakOnACorruptedCrcIsRetried)
{
  startSimulator();
  CorruptingStream stream(port_);
  DesAmplifier amp(stream, clientConfig());
  // Write 1 is the opcode, write 2 the 5 bytes LenM1, word, CRC: byte 6 is the CRC high byte.
  stream.corruptWrittenByte(6);
  const DesReply<DesStatus> st = amp.readStatus();
  ASSERT_EQ(st.result, DesResult::kOk);
  EXPECT_EQ(amp.counters().naks, 1u);
  EXPECT_EQ(amp.counters().retries, 1u);
  EXPECT_EQ(amp.counters().commands, 1u);
  EXPECT_EQ(sim_->rejectedFrames(), 1u);
  EXPECT_EQ(sim_->executedCount(DesOpCode::kReadSysStatus), 1u);
}

TEST_F(DesAmplifierTest, AnAnswerWithABadCrcIsRepeatedNotReissued)
{
  startSimulator();
  DesAmplifier amp(port_, clientConfig());
  sim_->corruptNextAnswerCrc();
  const DesReply<DesStatus> st = amp.readStatus();
  ASSERT_EQ(st.result, DesResult::kOk);
  EXPECT_TRUE(st.value.hall_found);
  EXPECT_EQ(amp.counters().crc_errors, 1u);
  EXPECT_EQ(amp.counters().retries, 1u);
  EXPECT_EQ(sim_->executedCount(DesOpCode::kReadSysStatus), 1u);
}

TEST_F(DesAmplifierTest, TimeoutWhenSilent)
{
  startSimulator();
  sim_->setSilent(true);
  DesAmplifier amp(port_, clientConfig(0.2, 2));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(amp.readStatus().result, DesResult::kTimeout);
  const auto elapsed = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(elapsed, std::chrono::milliseconds(550));  // 3 attempts x 0.2 s at least
  EXPECT_LT(elapsed, std::chrono::seconds(30));
  EXPECT_EQ(amp.counters().timeouts, 3u);
  EXPECT_EQ(amp.counters().retries, 2u);
  EXPECT_EQ(amp.counters().commands, 1u);
  EXPECT_EQ(amp.setVelocityRpm(100), DesResult::kTimeout);
  EXPECT_EQ(sim_->setpointRpm(), 0.0);

  sim_->setSilent(false);
  EXPECT_EQ(amp.readStatus().result, DesResult::kOk);
}

TEST_F(DesAmplifierTest, RecoversFromDroppedReceivedBytes)
{
  startSimulator(dropSimConfig());
  DesAmplifier amp(port_, clientConfig(0.8, 4));
  sim_->setDropEveryNthRxByte(23);
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(amp.readStatus().result, DesResult::kOk) << i;
    ASSERT_EQ(amp.setVelocityRpm(static_cast<std::int16_t>(100 * (i + 1))), DesResult::kOk) << i;
  }
  EXPECT_EQ(sim_->setpointRpm(), 400.0);
  EXPECT_GE(sim_->droppedBytes(), 1u);
  EXPECT_GE(amp.counters().retries, 1u);
  EXPECT_GE(amp.counters().timeouts, 1u);
  EXPECT_EQ(amp.counters().commands, 8u);
}

TEST_F(DesAmplifierTest, RecoversFromDroppedSentBytes)
{
  startSimulator(dropSimConfig());
  DesAmplifier amp(port_, clientConfig(0.8, 4));
  sim_->setDropEveryNthTxByte(23);
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(amp.readStatus().result, DesResult::kOk) << i;
    ASSERT_EQ(amp.setVelocityRpm(static_cast<std::int16_t>(-100 * (i + 1))), DesResult::kOk) << i;
  }
  EXPECT_EQ(sim_->setpointRpm(), -400.0);
  EXPECT_GE(sim_->droppedBytes(), 1u);
  EXPECT_GE(amp.counters().retries, 1u);
}

TEST_F(DesAmplifierTest, StopMotionIsNotRepeatedAfterALostAcknowledge)
{
  startSimulator();
  DesAmplifier amp(port_, clientConfig(0.5, 3));
  // The amplifier's bytes for StopMotion: 'O' (opcode), 'O' (data): the second one is lost.
  sim_->setDropEveryNthTxByte(2);
  EXPECT_EQ(amp.stopMotion(), DesResult::kTimeout);
  sim_->setDropEveryNthTxByte(0);
  EXPECT_EQ(amp.counters().retries, 0u);
  EXPECT_EQ(sim_->executedCount(DesOpCode::kStopMotion), 1u);
  EXPECT_TRUE(sim_->braking());
  // The status tells the truth afterwards.
  EXPECT_TRUE(amp.readStatus().value.braking);
}
