// Benchmarks of the drivers (scripts/bench drivers).
//
// BM_DesParse        the DES answer parser over a stream of valid answer frames mixed with
//                    random garbage (half of the bytes), bytes/s
// BM_RfidParse       the rsn_v1 reader codec over tag reports mixed with garbage, bytes/s
// BM_TagMemoryDecode decoding 72-byte tag memories, half of them corrupted, bytes/s
// BM_ControlLoopCpu  the base's 50 Hz control loop (BaseController + two DES clients) against
//                    two simulated amplifiers on pseudo-terminals, for 3 s of wall time; the
//                    loop thread's CPU time per wall second, as counter cpu_fraction

#include "rfid_stereo_nav/core/base/base_controller.h"
#include "rfid_stereo_nav/core/base/base_driver_config.h"
#include "rfid_stereo_nav/core/base/des_motor_amplifier.h"
#include "rfid_stereo_nav/core/common/clock.h"
#include "rfid_stereo_nav/core/drivers/des_protocol.h"
#include "rfid_stereo_nav/core/drivers/rfid_protocol.h"
#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/sim/device_server.h"

#include <benchmark/benchmark.h>
#include <time.h>

#include <chrono>
#include <random>
#include <thread>

using namespace rfid_stereo_nav::core;

namespace
{

/// @p frames interleaved with as many random bytes, in random-sized chunks.
std::vector<std::uint8_t> mixWithGarbage(const std::vector<std::vector<std::uint8_t>>& frames,
                                         std::size_t total_bytes)
{
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255), run(1, 40);
  std::vector<std::uint8_t> out;
  std::size_t i = 0;
  while (out.size() < total_bytes) {
    const std::vector<std::uint8_t>& f = frames[i++ % frames.size()];
    out.insert(out.end(), f.begin(), f.end());
    const int n = run(rng);
    for (int k = 0; k < n && out.size() < total_bytes; ++k) {
      out.push_back(static_cast<std::uint8_t>(byte(rng)));
    }
  }
  return out;
}

double threadCpuSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_DesParse(benchmark::State& state)
{
  std::vector<std::vector<std::uint8_t>> frames;
  for (const std::vector<std::uint16_t>& words :
       {std::vector<std::uint16_t>{0x0400}, std::vector<std::uint16_t>{0x03E8, 0x03E8},
        std::vector<std::uint16_t>{0x1234, 0x0001}}) {
    frames.push_back(encodeDesFrame(DesFrame{0x00, words}));
  }
  const std::vector<std::uint8_t> input = mixWithGarbage(frames, 1 << 20);
  std::size_t good = 0;
  for (auto _ : state) {
    DesFrameParser parser(DesFrameParser::Mode::kAnswer);
    for (const std::uint8_t b : input) good += parser.feed(b) == DesFrameParser::Event::kFrame;
  }
  benchmark::DoNotOptimize(good);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * input.size()));
}

void BM_RfidParse(benchmark::State& state)
{
  const std::unique_ptr<RfidCodec> codec = makeRfidCodec("rsn_v1");
  std::vector<std::vector<std::uint8_t>> frames;
  for (int k = 0; k < 8; ++k) {
    RfidMessage m;
    m.type = RfidMessageType::kTagReport;
    m.seq = static_cast<std::uint8_t>(k);
    m.tag_id = "E20034" + std::to_string(10 + k);
    m.antenna = k % 2;
    m.rssi_valid = true;
    m.rssi_dbm = -50 - k;
    if (k == 3) m.memory.assign(72, 0x11);
    frames.push_back(codec->encode(m));
  }
  const std::vector<std::uint8_t> input = mixWithGarbage(frames, 1 << 20);
  std::vector<RfidMessage> messages;
  for (auto _ : state) {
    const std::unique_ptr<RfidCodec> c = makeRfidCodec("rsn_v1");
    for (std::size_t at = 0; at < input.size(); at += 64) {
      c->feed(input.data() + at, std::min<std::size_t>(64, input.size() - at), messages);
      messages.clear();
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * input.size()));
}

void BM_TagMemoryDecode(benchmark::State& state)
{
  TagDescription d;
  d.kind = TagKind::kObstacle;
  d.object_class = ObjectClass::kChair;
  d.label = "red chair";
  const auto good = encodeTagMemory(d);
  std::vector<std::vector<std::uint8_t>> inputs;
  for (int k = 0; k < 64; ++k) {
    std::vector<std::uint8_t> b(good.begin(), good.end());
    if (k % 2) b[static_cast<std::size_t>(k)] ^= 0x5A;
    inputs.push_back(b);
  }
  std::size_t ok = 0;
  for (auto _ : state) {
    for (const auto& b : inputs) {
      TagDescription out;
      ok += decodeTagMemory(b, out) == TagMemoryStatus::kOk;
    }
  }
  benchmark::DoNotOptimize(ok);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * inputs.size() * 72));
}

void BM_ControlLoopCpu(benchmark::State& state)
{
  DesDeviceServer left_server, right_server;
  BaseDriverConfig config =
      loadBaseDriverConfig(std::string(RSN_SOURCE_DIR) + "/launch/config/base_driver.yaml");
  config.left.serial.device = left_server.path();
  config.right.serial.device = right_server.path();
  DesMotorAmplifier left(config.left), right(config.right);
  BaseController base(config.controller, left, right);
  const auto now = [] { return steadyNowSeconds(); };
  double cpu_fraction = 0.0;
  for (auto _ : state) {
    // Connect first (start-up sequence), then measure the steady loop.
    for (int i = 0; i < 200 && !(base.left().connected && base.right().connected); ++i) {
      base.step(now());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const double cpu0 = threadCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    auto next = start;
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(3)) {
      base.command(BodyTwist{0.3, 0.1}, now());
      base.step(now());
      next += std::chrono::milliseconds(20);
      std::this_thread::sleep_until(next);
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cpu_fraction = (threadCpuSeconds() - cpu0) / wall;
  }
  state.counters["cpu_fraction"] = cpu_fraction;
  state.counters["connected"] = base.left().connected && base.right().connected ? 1.0 : 0.0;
}

}  // namespace

BENCHMARK(BM_DesParse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RfidParse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TagMemoryDecode)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlLoopCpu)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

BENCHMARK_MAIN();
