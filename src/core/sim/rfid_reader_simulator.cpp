#include "rfid_stereo_nav/core/sim/rfid_reader_simulator.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rfid_stereo_nav::core
{
namespace
{

// Canonical upper-case id, or "" when @p tag_id cannot be sent.
std::string canonicalOrEmpty(const std::string& tag_id)
{
  std::vector<std::uint8_t> bytes;
  if (!tagIdFromHex(tag_id, bytes) || bytes.empty() || bytes.size() > kRfidMaxTagIdBytes) {
    return "";
  }
  return tagIdToHex(bytes.data(), bytes.size());
}

}  // namespace

void RfidReaderSimulatorParams::validate() const
{
  try {
    makeRfidCodec(codec);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("rfid reader simulator parameter 'codec' ") + e.what());
  }
  if (fitted_antennas.empty()) {
    throw ConfigError("rfid reader simulator parameter 'fitted_antennas' must not be empty");
  }
  for (int a : fitted_antennas) {
    if (a < 0 || a > 255) {
      throw ConfigError("rfid reader simulator parameter 'fitted_antennas' has antenna " +
                        std::to_string(a) + " outside 0-255");
    }
  }
}

RfidReaderSimulator::RfidReaderSimulator(const RfidReaderSimulatorParams& params) : params_(params)
{
  params_.validate();
  codec_ = makeRfidCodec(params_.codec);
}

void RfidReaderSimulator::setScene(RfidSceneCallback scene)
{
  std::lock_guard<std::mutex> lock(mutex_);
  scene_ = std::move(scene);
}

void RfidReaderSimulator::setTagMemory(const std::string& tag_id, const Memory& memory)
{
  const std::string id = canonicalOrEmpty(tag_id);
  if (id.empty()) throw std::invalid_argument("rfid simulator: tag id '" + tag_id + "' not hex");
  std::lock_guard<std::mutex> lock(mutex_);
  memories_[id] = memory;
}

std::optional<RfidReaderSimulator::Memory> RfidReaderSimulator::tagMemory(
    const std::string& tag_id) const
{
  const std::string id = canonicalOrEmpty(tag_id);
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = memories_.find(id);
  if (it == memories_.end()) return std::nullopt;
  return it->second;
}

void RfidReaderSimulator::corruptNextFrames(int frames)
{
  std::lock_guard<std::mutex> lock(mutex_);
  corrupt_frames_ += std::max(0, frames);
}

void RfidReaderSimulator::insertGarbage(std::vector<std::uint8_t> bytes)
{
  std::lock_guard<std::mutex> lock(mutex_);
  garbage_.insert(garbage_.end(), bytes.begin(), bytes.end());
}

void RfidReaderSimulator::dropNextTagReports(int reports)
{
  std::lock_guard<std::mutex> lock(mutex_);
  drop_reports_ += std::max(0, reports);
}

void RfidReaderSimulator::setSilent(bool silent)
{
  std::lock_guard<std::mutex> lock(mutex_);
  silent_ = silent;
}

RfidSimulatorCounters RfidReaderSimulator::counters() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  RfidSimulatorCounters c = counters_;
  c.codec = codec_->stats();
  return c;
}

int RfidReaderSimulator::serve(ByteStream& stream, double timeout_s)
{
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(std::max(0.0, timeout_s)));
  int decoded = 0;
  std::uint8_t buffer[512];
  std::vector<RfidMessage> messages;
  while (true) {
    const double remaining_s = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (remaining_s <= 0.0) return decoded;
    const long n = stream.read(buffer, sizeof(buffer), remaining_s);
    if (n < 0) return -1;
    if (n == 0) continue;
    messages.clear();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      codec_->feed(buffer, static_cast<std::size_t>(n), messages);
    }
    for (const RfidMessage& m : messages) {
      const bool request = m.type == RfidMessageType::kInventoryRequest ||
                           m.type == RfidMessageType::kReadMemoryRequest ||
                           m.type == RfidMessageType::kWriteMemoryRequest;
      // A reader frame echoed back to the device (a loop-back cable) is nobody's request.
      if (!request) continue;
      ++decoded;
      handle(stream, m);
    }
  }
}

void RfidReaderSimulator::handle(ByteStream& stream, const RfidMessage& request)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.requests;
    if (silent_) {
      ++counters_.ignored_silent;
      return;
    }
  }
  if (request.type == RfidMessageType::kInventoryRequest) {
    answerInventory(stream, request);
  } else {
    answerMemory(stream, request);
  }
}

void RfidReaderSimulator::answerInventory(ByteStream& stream, const RfidMessage& request)
{
  RfidSceneCallback scene;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int a : request.antennas) {
      if (std::find(params_.fitted_antennas.begin(), params_.fitted_antennas.end(), a) ==
          params_.fitted_antennas.end()) {
        sendError(stream, request, RfidStatus::kBadRequest);
        return;
      }
    }
    scene = scene_;
  }
  // The scene runs unlocked: a truth model may take its time, or call back into the simulator.
  std::vector<std::pair<int, RfidSighting>> sightings;
  if (scene) {
    for (int a : request.antennas) {
      for (RfidSighting& s : scene(a)) sightings.emplace_back(a, std::move(s));
    }
  }

  std::lock_guard<std::mutex> lock(mutex_);
  int count = 0;
  for (const auto& [antenna, s] : sightings) {
    RfidMessage report;
    report.type = RfidMessageType::kTagReport;
    report.seq = request.seq;
    report.antenna = antenna;
    report.tag_id = canonicalOrEmpty(s.tag_id);
    if (report.tag_id.empty()) {
      ++counters_.bad_sightings;
      continue;
    }
    report.rssi_valid = s.rssi_valid && std::isfinite(s.rssi_dbm);
    if (report.rssi_valid) {
      report.rssi_dbm = static_cast<int>(std::clamp(std::round(s.rssi_dbm), -128.0, 127.0));
    }
    seen_.insert(report.tag_id);
    if (params_.report_memory_in_inventory) {
      const Memory m = memoryOf(report.tag_id);
      report.memory.assign(m.begin(), m.end());
    }
    ++count;
    if (drop_reports_ > 0) {
      --drop_reports_;
      ++counters_.reports_dropped;
      continue;
    }
    send(stream, report);
    ++counters_.tag_reports;
  }
  RfidMessage end;
  end.type = RfidMessageType::kCycleEnd;
  end.seq = request.seq;
  end.tag_count = count;
  send(stream, end);
  ++counters_.inventories;
}

void RfidReaderSimulator::answerMemory(ByteStream& stream, const RfidMessage& request)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!memories_.count(request.tag_id) && !seen_.count(request.tag_id)) {
    sendError(stream, request, RfidStatus::kTagNotFound);
    return;
  }
  RfidMessage answer;
  answer.seq = request.seq;
  answer.tag_id = request.tag_id;
  if (request.type == RfidMessageType::kReadMemoryRequest) {
    const Memory m = memoryOf(request.tag_id);
    answer.type = RfidMessageType::kMemoryData;
    answer.memory.assign(m.begin(), m.end());
    ++counters_.memory_reads;
  } else {
    Memory m{};
    std::copy(request.memory.begin(), request.memory.end(), m.begin());
    memories_[request.tag_id] = m;
    answer.type = RfidMessageType::kWriteDone;
    ++counters_.memory_writes;
  }
  send(stream, answer);
}

void RfidReaderSimulator::sendError(ByteStream& stream, const RfidMessage& request,
                                    RfidStatus status)
{
  RfidMessage error;
  error.type = RfidMessageType::kError;
  error.seq = request.seq;
  error.status = static_cast<std::uint16_t>(status);
  error.failed_request = request.type;
  send(stream, error);
  ++counters_.errors_sent;
}

void RfidReaderSimulator::send(ByteStream& stream, const RfidMessage& message)
{
  std::vector<std::uint8_t> frame = codec_->encode(message);
  if (corrupt_frames_ > 0) {
    --corrupt_frames_;
    ++counters_.frames_corrupted;
    frame.back() ^= 0x5A;
  }
  if (!garbage_.empty()) {
    counters_.garbage_bytes += garbage_.size();
    stream.write(garbage_.data(), garbage_.size());
    garbage_.clear();
  }
  // A failed write means the host hung up; serve() sees it on its next read.
  stream.write(frame.data(), frame.size());
}

RfidReaderSimulator::Memory RfidReaderSimulator::memoryOf(const std::string& tag_id) const
{
  const auto it = memories_.find(tag_id);
  return it == memories_.end() ? Memory{} : it->second;
}

}  // namespace rfid_stereo_nav::core
