#include "rfid_stereo_nav/core/sim/des_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/drivers/serial_port.h"

using namespace rfid_stereo_nav::core;

namespace
{

using Bytes = std::vector<std::uint8_t>;
constexpr std::uint8_t kO = 0x4F;  // 'O'
constexpr std::uint8_t kF = 0x46;  // 'F'

// The host's side of the link, in memory, 1 ms per byte.
class MemoryHost
{
 public:
  explicit MemoryHost(DesSimulator& sim) : sim_(sim) {}

  Bytes send(const Bytes& bytes)
  {
    Bytes out;
    for (std::uint8_t b : bytes) {
      t_s_ += 0.001;
      const Bytes r = sim_.feed(b, t_s_);
      out.insert(out.end(), r.begin(), r.end());
    }
    return out;
  }
  Bytes send(std::uint8_t byte) { return send(Bytes{byte}); }
  void pause(double s) { t_s_ += s; }

  // The whole handshake for @p request; returns the answer words (none for write commands).
  std::vector<std::uint16_t> run(const DesFrame& request)
  {
    EXPECT_EQ(send(request.opcode), Bytes{kO});
    const Bytes r = send(encodeDesFrameBody(request));
    if (desAnswerWords(request) == 0) {
      EXPECT_EQ(r, Bytes{kO});
      return {};
    }
    EXPECT_EQ(r, (Bytes{kO, 0x00}));
    Bytes whole{0x00};
    const Bytes body = send(kO);
    whole.insert(whole.end(), body.begin(), body.end());
    DesFrame answer;
    EXPECT_EQ(decodeDesFrame(whole.data(), whole.size(), answer), DesDecodeStatus::kOk);
    EXPECT_TRUE(send(kO).empty());
    return answer.words;
  }

 private:
  DesSimulator& sim_;
  double t_s_ = 0.0;
};

// A simulator with SysConfig bit 12 set, enabled, with @p accel_rpm_per_s.
void enableMotor(DesSimulator& sim, MemoryHost& host, std::uint32_t accel_rpm_per_s)
{
  sim.setParam(DesParam::kAcceleration, accel_rpm_per_s);
  host.run(des_command::setTempParam16(DesParam::kSysConfig, DesParam::kSysConfigEnableBySoftware));
  host.run(des_command::enable(true));
  ASSERT_TRUE(sim.enabled());
}

}  // namespace

TEST(DesSimulator, AcknowledgesKnownOpCodesAndRejectsUnknownOnes)
{
  DesSimulator sim;
  MemoryHost host(sim);
  EXPECT_EQ(host.send(0x99), Bytes{kF});
  EXPECT_EQ(host.send(0x00), Bytes{kF});
  EXPECT_EQ(host.send(0x01), Bytes{kO});
}

TEST(DesSimulator, AnswersReadSysStatusByteExact)
{
  DesSimulator sim;
  MemoryHost host(sim);
  // PROTOCOLS.md vector: ReadSysStatus = 01 | 00 00 00 B4 76.
  EXPECT_EQ(host.send(0x01), Bytes{kO});
  EXPECT_EQ(host.send({0x00, 0x00, 0x00, 0xB4, 0x76}), (Bytes{kO, 0x00}));
  // Power-up: b1 hall found, b2 rotor position found, b12 current offsets detected = 0x1006.
  const DesFrame expected = desAnswerFrame({0x1006});
  EXPECT_EQ(host.send(kO), encodeDesFrameBody(expected));
  EXPECT_TRUE(host.send(kO).empty());
  EXPECT_EQ(sim.executedCount(DesOpCode::kReadSysStatus), 1u);
}

TEST(DesSimulator, BadCrcAndMalformedFramesGetF)
{
  DesSimulator sim;
  MemoryHost host(sim);
  // SetVelocity(+1000) with the CRC's high byte damaged.
  EXPECT_EQ(host.send(0x21), Bytes{kO});
  EXPECT_EQ(host.send({0x00, 0xE8, 0x03, 0x8F, 0x69}), Bytes{kF});
  EXPECT_EQ(sim.setpointRpm(), 0.0);
  // Enable(2): good CRC, but not a value Enable knows.
  const DesFrame enable2{0x05, {2}};
  EXPECT_EQ(host.send(0x05), Bytes{kO});
  EXPECT_EQ(host.send(encodeDesFrameBody(enable2)), Bytes{kF});
  EXPECT_EQ(sim.rejectedFrames(), 2u);
  EXPECT_EQ(sim.executedCount(DesOpCode::kSetVelocity), 0u);
  host.run(des_command::setVelocity(1000));
  EXPECT_EQ(sim.setpointRpm(), 1000.0);
}

TEST(DesSimulator, RepeatsTheWholeAnswerAfterTheHostsF)
{
  DesSimulator sim;
  MemoryHost host(sim);
  sim.corruptNextAnswerCrc();
  EXPECT_EQ(host.send(0x01), Bytes{kO});
  EXPECT_EQ(host.send(encodeDesFrameBody(des_command::readSysStatus())), (Bytes{kO, 0x00}));
  const Bytes good = encodeDesFrameBody(desAnswerFrame({0x1006}));
  const Bytes bad = host.send(kO);
  ASSERT_EQ(bad.size(), good.size());
  EXPECT_NE(bad, good);
  EXPECT_EQ(Bytes(bad.begin(), bad.end() - 2), Bytes(good.begin(), good.end() - 2));
  EXPECT_EQ(host.send(kF), Bytes{0x00});
  EXPECT_EQ(host.send(kO), good);
  EXPECT_TRUE(host.send(kO).empty());
  // Executed once, answered twice.
  EXPECT_EQ(sim.executedCount(DesOpCode::kReadSysStatus), 1u);
}

TEST(DesSimulator, SilentWhenUnplugged)
{
  DesSimulator sim;
  MemoryHost host(sim);
  sim.setSilent(true);
  EXPECT_TRUE(host.send(0x01).empty());
  EXPECT_TRUE(host.send(encodeDesFrameBody(des_command::readSysStatus())).empty());
  EXPECT_EQ(sim.executedCount(DesOpCode::kReadSysStatus), 0u);
  sim.setSilent(false);
  EXPECT_EQ(host.run(des_command::readSysStatus()).size(), 1u);
}

TEST(DesSimulator, RampsToTheSetPointUnderTheAcceleration)
{
  DesSimulator sim;
  MemoryHost host(sim);
  enableMotor(sim, host, 1000);
  host.run(des_command::setVelocity(1000));
  sim.step(0.5);
  EXPECT_NEAR(sim.actualRpm(), 500.0, 1e-9);
  sim.step(0.25);
  EXPECT_NEAR(sim.actualRpm(), 750.0, 1e-9);
  sim.step(0.5);  // reaches 1000 after 0.25 s and holds
  EXPECT_NEAR(sim.actualRpm(), 1000.0, 1e-9);
  sim.step(2.0);
  EXPECT_NEAR(sim.actualRpm(), 1000.0, 1e-9);
  host.run(des_command::setVelocity(-1000));
  sim.step(1.0);
  EXPECT_NEAR(sim.actualRpm(), 0.0, 1e-9);
  sim.step(1.0);
  EXPECT_NEAR(sim.actualRpm(), -1000.0, 1e-9);
  const std::vector<std::uint16_t> v =
      host.run(des_command::readVelocityIsMust(DesSampling::kMean));
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(static_cast<std::int16_t>(v[0]), -1000);
  EXPECT_EQ(static_cast<std::int16_t>(v[1]), -1000);
}

TEST(DesSimulator, AccelerationWrittenOverTheLinkIsUsed)
{
  DesSimulator sim;
  MemoryHost host(sim);
  enableMotor(sim, host, 1000);
  host.run(des_command::setTempParam16(DesParam::kAcceleration, 4000));
  EXPECT_EQ(sim.param(DesParam::kAcceleration), 4000u);
  host.run(des_command::setVelocity(2000));
  sim.step(0.25);
  EXPECT_NEAR(sim.actualRpm(), 1000.0, 1e-9);
}

TEST(DesSimulator, SetPointIsClampedToTheMaxSpeed)
{
  DesSimulator sim;
  MemoryHost host(sim);
  host.run(des_command::setTempParam16(DesParam::kMaxSpeed, 3000));
  host.run(des_command::setVelocity(5000));
  EXPECT_EQ(sim.setpointRpm(), 3000.0);
  host.run(des_command::setVelocity(-5000));
  EXPECT_EQ(sim.setpointRpm(), -3000.0);
}

TEST(DesSimulator, EncoderIntegratesQuadratureCounts)
{
  DesSimulator sim;
  MemoryHost host(sim);
  enableMotor(sim, host, 1200);
  sim.setParam(DesParam::kEncoderResolution, 500);  // 500 lines = 2000 counts per turn
  host.run(des_command::setVelocity(600));
  // 0 -> 600 rpm in 0.5 s: mean 300 rpm for 0.5 s = 2.5 turns = 5000 counts.
  sim.step(0.5);
  EXPECT_EQ(sim.encoderCounter(), 5000u);
  // 600 rpm = 10 turns/s: 20000 counts per second, also in small steps.
  for (int i = 0; i < 100; ++i) sim.step(0.01);
  EXPECT_NEAR(static_cast<double>(sim.encoderCounter()), 25000.0, 1.0);
  EXPECT_TRUE(sim.status().index_found);
}

TEST(DesSimulator, EncoderCountsPerLineIsConfigurable)
{
  DesSimulatorConfig config;
  config.protocol.encoder_counts_per_line = 1;
  DesSimulator sim(config);
  MemoryHost host(sim);
  enableMotor(sim, host, 0);  // 0 = no ramp
  sim.setParam(DesParam::kEncoderResolution, 500);
  host.run(des_command::setVelocity(600));
  sim.step(1.0);  // 10 turns x 500
  EXPECT_EQ(sim.encoderCounter(), 5000u);
}

TEST(DesSimulator, EncoderWrapsAsA32BitCounter)
{
  DesSimulator sim;
  MemoryHost host(sim);
  enableMotor(sim, host, 0);
  sim.setParam(DesParam::kEncoderResolution, 500);
  sim.setEncoderCounter(0xFFFFFF00u);  // -256
  host.run(des_command::setVelocity(600));
  sim.step(0.1);  // +2000 counts
  EXPECT_EQ(sim.encoderCounter(), 1744u);
  sim.setEncoderCounter(100);
  host.run(des_command::setVelocity(-600));
  sim.step(0.1);  // -2000 counts: 100 - 2000 = -1900
  EXPECT_EQ(sim.encoderCounter(), 4294965396u);
}

TEST(DesSimulator, PositionParametersInBothWordOrders)
{
  for (DesWordOrder order : {DesWordOrder::kLowFirst, DesWordOrder::kHighFirst}) {
    DesSimulatorConfig config;
    config.protocol.word_order = order;
    DesSimulator sim(config);
    MemoryHost host(sim);
    sim.setEncoderCounter(0x12345678u);
    const auto w = host.run(des_command::readTempParam(143, DesParamFormat::k32Bit));
    ASSERT_EQ(w.size(), 2u);
    if (order == DesWordOrder::kLowFirst) {
      EXPECT_EQ(w, (std::vector<std::uint16_t>{0x5678, 0x1234}));
    } else {
      EXPECT_EQ(w, (std::vector<std::uint16_t>{0x1234, 0x5678}));
    }
    EXPECT_EQ(host.run(des_command::readTempParam(136, DesParamFormat::k32Bit)), w);
    // A 16-bit read gets the low half.
    EXPECT_EQ(host.run(des_command::readTempParam(143, DesParamFormat::k16Bit)),
              (std::vector<std::uint16_t>{0x5678}));
    host.run(des_command::setTempParam32(143, 0xCAFEF00Du, order));
    EXPECT_EQ(sim.encoderCounter(), 0xCAFEF00Du);
  }
}

TEST(DesSimulator, AlternativePositionParameterNumbers)
{
  DesSimulatorConfig config;
  config.protocol.rotor_position_param = 135;
  config.protocol.encoder_counter_param = 142;
  DesSimulator sim(config);
  MemoryHost host(sim);
  sim.setEncoderCounter(77);
  EXPECT_EQ(host.run(des_command::readTempParam(142, DesParamFormat::k32Bit)),
            (std::vector<std::uint16_t>{77, 0}));
  EXPECT_EQ(host.run(des_command::readTempParam(143, DesParamFormat::k32Bit)),
            (std::vector<std::uint16_t>{0, 0}));
}

TEST(DesSimulator, OverCurrentStopsTheMotorUntilClearError)
{
  DesSimulator sim;
  MemoryHost host(sim);
  enableMotor(sim, host, 1000);
  host.run(des_command::setVelocity(1000));
  sim.step(1.0);
  ASSERT_NEAR(sim.actualRpm(), 1000.0, 1e-9);
  sim.injectOverCurrent();
  EXPECT_EQ(sim.errorWord(), DesErrorBit::kOverCurrent);
  EXPECT_EQ(host.run(des_command::readError()), (std::vector<std::uint16_t>{0x0010}));
  const auto st = host.run(des_command::readSysStatus());
  ASSERT_EQ(st.size(), 1u);
  EXPECT_TRUE(st[0] & (1u << 9));
  sim.step(1.0);
  EXPECT_NEAR(sim.actualRpm(), 0.0, 1e-9);
  sim.step(1.0);
  EXPECT_NEAR(sim.actualRpm(), 0.0, 1e-9);
  host.run(des_command::clearError());
  EXPECT_EQ(sim.errorWord(), 0);
  EXPECT_FALSE(sim.status().error);
  sim.step(1.0);
  EXPECT_NEAR(sim.actualRpm(), 1000.0, 1e-9);
}

TEST(DesSimulator, PersistentUnderVoltageSurvivesClearError)
{
  DesSimulator sim;
  MemoryHost host(sim);
  sim.injectUnderVoltage(true);
  host.run(des_command::clearError());
  EXPECT_EQ(sim.errorWord(), DesErrorBit::kSupplyVoltageLow);
  EXPECT_EQ(sim.errorWord(), 0x0080);
  sim.removePersistentFaults();
  EXPECT_TRUE(sim.status().error);  // latched until cleared
  host.run(des_command::clearError());
  EXPECT_EQ(sim.errorWord(), 0);
}

TEST(DesSimulator, StopMotionTogglesTheBrake)
{
  DesSimulator sim;
  MemoryHost host(sim);
  enableMotor(sim, host, 1000);
  host.run(des_command::setVelocity(500));
  sim.step(1.0);
  ASSERT_NEAR(sim.actualRpm(), 500.0, 1e-9);
  host.run(des_command::stopMotion());
  EXPECT_TRUE(sim.braking());
  EXPECT_TRUE(sim.status().braking);
  sim.step(1.0);
  EXPECT_NEAR(sim.actualRpm(), 0.0, 1e-9);
  host.run(des_command::stopMotion());
  EXPECT_FALSE(sim.braking());
  sim.step(1.0);
  EXPECT_NEAR(sim.actualRpm(), 500.0, 1e-9);
}

TEST(DesSimulator, EnableNeedsSysConfigBit12)
{
  DesSimulator sim;
  MemoryHost host(sim);
  host.run(des_command::enable(true));
  EXPECT_FALSE(sim.enabled());
  host.run(des_command::setTempParam16(DesParam::kSysConfig, DesParam::kSysConfigEnableBySoftware));
  host.run(des_command::enable(true));
  EXPECT_TRUE(sim.enabled());
  EXPECT_TRUE(sim.status().enabled);
  host.run(des_command::enable(false));
  EXPECT_FALSE(sim.enabled());
}

TEST(DesSimulator, DropsEveryNthReceivedByte)
{
  DesSimulator sim;
  MemoryHost host(sim);
  sim.setDropEveryNthRxByte(2);
  EXPECT_EQ(host.send(0x01), Bytes{kO});  // byte 1 passes
  EXPECT_TRUE(host.send(0x00).empty());   // byte 2 (LenM1) dropped
  EXPECT_EQ(sim.droppedBytes(), 1u);
  sim.setDropEveryNthRxByte(0);
  host.pause(1.0);  // the partial frame times out
  EXPECT_EQ(host.run(des_command::readSysStatus()).size(), 1u);
}

TEST(DesSimulator, DropsEveryNthSentByte)
{
  DesSimulator sim;
  MemoryHost host(sim);
  sim.setDropEveryNthTxByte(2);
  EXPECT_EQ(host.send(0x05), Bytes{kO});                                           // tx 1
  EXPECT_TRUE(host.send(encodeDesFrameBody(des_command::enable(false))).empty());  // tx 2
  EXPECT_EQ(sim.droppedBytes(), 1u);
  EXPECT_EQ(sim.executedCount(DesOpCode::kEnable), 1u);  // executed, only the 'O' was lost
}

TEST(DesSimulator, APauseDropsAPartialFrame)
{
  DesSimulatorConfig config;
  config.inter_byte_timeout_s = 0.04;
  DesSimulator sim(config);
  MemoryHost host(sim);
  EXPECT_EQ(host.send(0x21), Bytes{kO});
  host.pause(0.5);
  // Taken as a new opcode: 0x00 is none.
  EXPECT_EQ(host.send(0x00), Bytes{kF});
  EXPECT_TRUE(host.run(des_command::setVelocity(10)).empty());
  EXPECT_EQ(sim.setpointRpm(), 10.0);
}

TEST(DesSimulator, ANewOpCodeAbandonsAnUnacknowledgedAnswer)
{
  DesSimulator sim;
  MemoryHost host(sim);
  EXPECT_EQ(host.send(0x01), Bytes{kO});
  EXPECT_EQ(host.send(encodeDesFrameBody(des_command::readSysStatus())), (Bytes{kO, 0x00}));
  // ReadError instead of the 'O' for the answer opcode: a new command, handled in full.
  EXPECT_EQ(host.send(0x02), Bytes{kO});
  EXPECT_EQ(host.send(encodeDesFrameBody(des_command::readError())), (Bytes{kO, 0x00}));
  EXPECT_EQ(host.send(kO), encodeDesFrameBody(desAnswerFrame({0})));
  EXPECT_TRUE(host.send(kO).empty());
  EXPECT_EQ(sim.executedCount(DesOpCode::kReadError), 1u);
}

TEST(DesSimulator, ParametersRamEepromAndReset)
{
  DesSimulator sim;
  MemoryHost host(sim);
  const std::uint32_t original = sim.param(DesParam::kMaxSpeed);
  host.run(des_command::setTempParam16(DesParam::kMaxSpeed, 1234));
  EXPECT_EQ(host.run(des_command::readTempParam(DesParam::kMaxSpeed, DesParamFormat::k16Bit)),
            (std::vector<std::uint16_t>{1234}));
  host.run(des_command::resetTempParam());
  EXPECT_EQ(sim.param(DesParam::kMaxSpeed), original);
  host.run(des_command::setTempParam16(DesParam::kMaxSpeed, 4321));
  host.run(des_command::saveTempParam());
  EXPECT_EQ(sim.eepromParam(DesParam::kMaxSpeed), 4321u);
  host.run(des_command::setTempParam16(DesParam::kMaxSpeed, 99));
  sim.setEncoderCounter(5);
  host.run(des_command::setTempParam16(DesParam::kSysConfig, DesParam::kSysConfigEnableBySoftware));
  host.run(des_command::enable(true));
  host.run(des_command::reset());
  EXPECT_EQ(sim.param(DesParam::kMaxSpeed), 4321u);
  EXPECT_FALSE(sim.enabled());
  EXPECT_EQ(sim.encoderCounter(), 0u);
}

TEST(DesSimulator, VersionAndCurrent)
{
  DesSimulatorConfig config;
  config.version = DesVersion{1, 2, 3, 4};
  DesSimulator sim(config);
  MemoryHost host(sim);
  EXPECT_EQ(host.run(des_command::readVersion()), (std::vector<std::uint16_t>{1, 2, 3, 4}));
  host.run(des_command::setCurrent(-500));
  EXPECT_EQ(sim.setpointCurrentMa(), -500);
  auto c = host.run(des_command::readCurrentIsMust(DesSampling::kRealTime));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(static_cast<std::int16_t>(c[0]), 0);  // not driven: no current
  EXPECT_EQ(static_cast<std::int16_t>(c[1]), -500);
  enableMotor(sim, host, 1000);
  c = host.run(des_command::readCurrentIsMust(DesSampling::kMean));
  EXPECT_EQ(static_cast<std::int16_t>(c[0]), -500);
}

TEST(DesSimulator, RejectsBadConfigAndSteps)
{
  DesSimulatorConfig bad;
  bad.inter_byte_timeout_s = 0.0;
  EXPECT_THROW(DesSimulator{bad}, ConfigError);
  DesSimulatorConfig bad_protocol;
  bad_protocol.protocol.encoder_counter_param = 136;
  EXPECT_THROW(DesSimulator{bad_protocol}, ConfigError);
  DesSimulator sim;
  EXPECT_THROW(sim.step(-0.1), std::invalid_argument);
  EXPECT_THROW(sim.step(std::nan("")), std::invalid_argument);
  EXPECT_NO_THROW(sim.step(0.0));
}

TEST(DesSimulator, ServesAPseudoTerminal)
{
  PseudoTerminal pty;
  SerialPort port(SerialConfig{pty.path(), 38400});
  ASSERT_TRUE(port.open());
  DesSimulatorConfig config;
  config.inter_byte_timeout_s = 10.0;  // the test pauses between serve() calls
  DesSimulator sim(config);
  const std::uint8_t op = 0x01;
  ASSERT_TRUE(port.write(&op, 1));
  ASSERT_TRUE(sim.serve(pty.device(), 0.5));
  std::uint8_t in[16];
  ASSERT_EQ(port.read(in, sizeof(in), 2.0), 1);
  EXPECT_EQ(in[0], kO);
  const Bytes body = encodeDesFrameBody(des_command::readSysStatus());
  ASSERT_TRUE(port.write(body.data(), body.size()));
  ASSERT_TRUE(sim.serve(pty.device(), 0.5));
  long got = 0;
  for (int i = 0; i < 20 && got < 2; ++i) got += port.read(in + got, sizeof(in) - got, 0.2);
  ASSERT_EQ(got, 2);
  EXPECT_EQ(in[0], kO);
  EXPECT_EQ(in[1], 0x00);
}
