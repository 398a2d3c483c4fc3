#include "rfid_stereo_nav/core/drivers/rfid_reader.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rfid_stereo_nav::core
{
namespace
{

[[noreturn]] void badParam(const std::string& field, const std::string& reason)
{
  throw ConfigError("rfid reader parameter '" + field + "' " + reason);
}

// Empty when @p antennas is a usable request, else why not.
std::string antennaProblem(const std::vector<int>& antennas)
{
  if (antennas.empty()) return "must list at least one antenna";
  if (antennas.size() > kRfidMaxAntennasPerRequest) return "lists more than 16 antennas";
  for (std::size_t i = 0; i < antennas.size(); ++i) {
    if (antennas[i] < 0 || antennas[i] > 255) {
      return "has antenna " + std::to_string(antennas[i]) + " outside 0-255";
    }
    if (std::find(antennas.begin(), antennas.begin() + static_cast<std::ptrdiff_t>(i),
                  antennas[i]) != antennas.begin() + static_cast<std::ptrdiff_t>(i)) {
      return "lists antenna " + std::to_string(antennas[i]) + " twice";
    }
  }
  return "";
}

std::string canonicalTagId(const std::string& tag_id)
{
  std::vector<std::uint8_t> bytes;
  if (!tagIdFromHex(tag_id, bytes) || bytes.empty() || bytes.size() > kRfidMaxTagIdBytes) {
    throw std::invalid_argument("rfid reader: tag id '" + tag_id + "' is not 1-" +
                                std::to_string(kRfidMaxTagIdBytes) + " bytes of hex");
  }
  return tagIdToHex(bytes.data(), bytes.size());
}

}  // namespace

const char* toString(RfidFailure failure)
{
  switch (failure) {
    case RfidFailure::kNone:
      return "ok";
    case RfidFailure::kTimeout:
      return "timeout";
    case RfidFailure::kStreamClosed:
      return "stream closed";
    case RfidFailure::kIncompleteCycle:
      return "incomplete cycle";
    case RfidFailure::kReaderError:
      return "reader error";
  }
  return "?";
}

void RfidReaderParams::validate() const
{
  try {
    makeRfidCodec(codec);
  } catch (const ConfigError& e) {
    badParam("codec", e.what());
  }
  const std::string problem = antennaProblem(antennas);
  if (!problem.empty()) badParam("antennas", problem);
  if (!(std::isfinite(cycle_timeout_s) && cycle_timeout_s > 0.0)) {
    badParam("cycle_timeout_s", "must be a finite number > 0 [s]");
  }
  if (!(std::isfinite(memory_timeout_s) && memory_timeout_s > 0.0)) {
    badParam("memory_timeout_s", "must be a finite number > 0 [s]");
  }
  if (retries < 0 || retries > 10) badParam("retries", "must be in 0-10");
}

RfidReader::RfidReader(ByteStream& stream, const RfidReaderParams& params)
    : stream_(stream), params_(params)
{
  params_.validate();
  codec_ = makeRfidCodec(params_.codec);
}

RfidReaderCounters RfidReader::counters() const
{
  RfidReaderCounters c = counters_;
  const RfidCodecStats& s = codec_->stats();
  c.crc_errors = s.crc_errors;
  c.resyncs = s.resyncs;
  c.discarded_bytes = s.discarded_bytes;
  c.malformed_frames = s.malformed_frames;
  return c;
}

bool RfidReader::send(const RfidMessage& request)
{
  if (!stream_.isOpen()) return false;
  const std::vector<std::uint8_t> frame = codec_->encode(request);
  return stream_.write(frame.data(), frame.size());
}

template <class Handler>
RfidReader::Wait RfidReader::waitFor(Clock::time_point deadline, Handler&& handler)
{
  std::vector<RfidMessage> parsed;
  std::uint8_t buffer[512];
  while (true) {
    // Messages parsed past the end of an earlier operation wait here: they are judged (and
    // counted as ignored) by the operation that reads them, never silently lost.
    while (!inbox_.empty()) {
      const RfidMessage m = std::move(inbox_.front());
      inbox_.pop_front();
      if (handler(m)) return Wait::kDone;
    }
    const double remaining_s = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (remaining_s <= 0.0) return Wait::kTimeout;
    const long n = stream_.read(buffer, sizeof(buffer), remaining_s);
    if (n < 0) return Wait::kClosed;
    if (n == 0) continue;
    parsed.clear();
    codec_->feed(buffer, static_cast<std::size_t>(n), parsed);
    inbox_.insert(inbox_.end(), parsed.begin(), parsed.end());
  }
}

RfidInventoryResult RfidReader::runInventory()
{
  return runInventory(params_.antennas, params_.cycle_timeout_s);
}

RfidInventoryResult RfidReader::runInventory(const std::vector<int>& antennas, double timeout_s)
{
  const std::string problem = antennaProblem(antennas);
  if (!problem.empty()) throw std::invalid_argument("rfid reader: runInventory " + problem);
  if (!(std::isfinite(timeout_s) && timeout_s > 0.0)) {
    throw std::invalid_argument("rfid reader: runInventory timeout must be > 0 s");
  }

  RfidInventoryResult result;
  auto fail = [&](RfidFailure failure, const std::string& detail) {
    ++counters_.failed_cycles;
    result.failure = failure;
    result.detail = detail;
    result.cycle = RfidCycle{};
    return result;
  };

  RfidMessage request;
  request.type = RfidMessageType::kInventoryRequest;
  request.seq = next_seq_++;
  request.antennas = antennas;
  const Clock::time_point start = Clock::now();
  if (!send(request)) {
    ++counters_.stream_failures;
    return fail(RfidFailure::kStreamClosed, "cannot send the inventory request");
  }

  RfidCycle cycle;
  cycle.antennas = antennas;
  bool reader_error = false;
  auto handler = [&](const RfidMessage& m) {
    const bool answers_this =
        m.seq == request.seq &&
        (m.type == RfidMessageType::kTagReport || m.type == RfidMessageType::kCycleEnd ||
         (m.type == RfidMessageType::kError &&
          m.failed_request == RfidMessageType::kInventoryRequest));
    if (!answers_this) {
      ++counters_.ignored_frames;
      return false;
    }
    if (m.status != 0) {
      reader_error = true;
      result.status = m.status;
      return true;
    }
    if (m.type == RfidMessageType::kCycleEnd) {
      result.reports_announced = m.tag_count;
      return true;
    }
    if (std::find(antennas.begin(), antennas.end(), m.antenna) == antennas.end()) {
      // Not kept, so the end-of-cycle count exposes the cycle as suspect.
      ++counters_.ignored_frames;
      return false;
    }
    RfidTagRead read;
    read.tag_id = m.tag_id;
    read.antenna = m.antenna;
    read.rssi_valid = m.rssi_valid;
    read.rssi_dbm = m.rssi_valid ? static_cast<double>(m.rssi_dbm) : 0.0;
    read.memory = m.memory;
    cycle.reads.push_back(std::move(read));
    return false;
  };
  const Wait wait = waitFor(
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s)),
      handler);
  result.reports_received = static_cast<int>(cycle.reads.size());
  cycle.duration_s = std::chrono::duration<double>(Clock::now() - start).count();

  std::ostringstream detail;
  switch (wait) {
    case Wait::kClosed:
      ++counters_.stream_failures;
      return fail(RfidFailure::kStreamClosed, "stream closed during the inventory cycle");
    case Wait::kTimeout:
      ++counters_.timeouts;
      detail << "no end of cycle within " << timeout_s << " s (" << result.reports_received
             << " tag reports received)";
      return fail(RfidFailure::kTimeout, detail.str());
    case Wait::kDone:
      break;
  }
  if (reader_error) {
    ++counters_.reader_errors;
    return fail(RfidFailure::kReaderError,
                "reader refused the inventory: " + describeRfidStatus(result.status));
  }
  if (result.reports_announced != result.reports_received) {
    ++counters_.incomplete_cycles;
    detail << "reader reported " << result.reports_announced << " tags, " << result.reports_received
           << " reports arrived intact";
    return fail(RfidFailure::kIncompleteCycle, detail.str());
  }
  ++counters_.cycles;
  readNewMemories(cycle);
  result.cycle = std::move(cycle);
  return result;
}

void RfidReader::readNewMemories(RfidCycle& cycle)
{
  for (const RfidTagRead& r : cycle.reads) {
    if (r.memory.size() == kTagMemoryBytes) memory_known_.insert(r.tag_id);
  }
  if (!params_.read_memory_on_first_sight) return;
  std::set<std::string> tried;
  for (RfidTagRead& r : cycle.reads) {
    if (memory_known_.count(r.tag_id) || !tried.insert(r.tag_id).second) continue;
    RfidMemoryResult m = readMemory(r.tag_id);
    if (!m.ok()) continue;
    r.memory = std::move(m.memory);
    memory_known_.insert(r.tag_id);
  }
}

RfidMemoryResult RfidReader::readMemory(const std::string& tag_id)
{
  RfidMessage request;
  request.type = RfidMessageType::kReadMemoryRequest;
  request.tag_id = canonicalTagId(tag_id);
  return memoryOperation(std::move(request));
}

RfidMemoryResult RfidReader::writeMemory(const std::string& tag_id,
                                         const std::array<std::uint8_t, kTagMemoryBytes>& memory)
{
  RfidMessage request;
  request.type = RfidMessageType::kWriteMemoryRequest;
  request.tag_id = canonicalTagId(tag_id);
  request.memory.assign(memory.begin(), memory.end());
  RfidMemoryResult result = memoryOperation(request);
  // Whatever the outcome, the tag may now hold new bytes: read them at its next sighting.
  memory_known_.erase(request.tag_id);
  return result;
}

RfidMemoryResult RfidReader::memoryOperation(RfidMessage request)
{
  const bool is_read = request.type == RfidMessageType::kReadMemoryRequest;
  const RfidMessageType answer_type =
      is_read ? RfidMessageType::kMemoryData : RfidMessageType::kWriteDone;
  const char* what = is_read ? "memory read" : "memory write";
  RfidMemoryResult result;
  // The answer of an earlier attempt that arrives late is as good as this attempt's: same tag,
  // same request.
  std::vector<std::uint8_t> seqs;
  for (int attempt = 0; attempt <= params_.retries; ++attempt) {
    if (attempt > 0) ++counters_.retries;
    request.seq = next_seq_++;
    seqs.push_back(request.seq);
    result.attempts = attempt + 1;
    if (!send(request)) {
      ++counters_.stream_failures;
      ++counters_.memory_failures;
      result.failure = RfidFailure::kStreamClosed;
      result.detail = std::string("cannot send the ") + what + " request";
      return result;
    }
    bool answered_ok = false;
    auto handler = [&](const RfidMessage& m) {
      const bool ours = std::find(seqs.begin(), seqs.end(), m.seq) != seqs.end();
      const bool answer = m.type == answer_type && m.tag_id == request.tag_id;
      const bool error = m.type == RfidMessageType::kError && m.failed_request == request.type;
      if (!ours || !(answer || error)) {
        ++counters_.ignored_frames;
        return false;
      }
      answered_ok = answer && m.status == 0;
      result.status = m.status;
      if (answered_ok && is_read) result.memory = m.memory;
      return true;
    };
    const Wait wait =
        waitFor(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(params_.memory_timeout_s)),
                handler);
    if (wait == Wait::kClosed) {
      ++counters_.stream_failures;
      ++counters_.memory_failures;
      result.failure = RfidFailure::kStreamClosed;
      result.detail = std::string("stream closed during the ") + what;
      return result;
    }
    if (wait == Wait::kDone && answered_ok) {
      ++(is_read ? counters_.memory_reads : counters_.memory_writes);
      result.failure = RfidFailure::kNone;
      result.detail.clear();
      return result;
    }
    if (wait == Wait::kTimeout) {
      ++counters_.timeouts;
      result.failure = RfidFailure::kTimeout;
      result.detail = std::string("no answer to the ") + what + " of tag " + request.tag_id;
    } else {
      ++counters_.reader_errors;
      result.failure = RfidFailure::kReaderError;
      result.detail = std::string(what) + " of tag " + request.tag_id +
                      " failed: " + describeRfidStatus(result.status);
    }
  }
  ++counters_.memory_failures;
  result.detail += " (" + std::to_string(result.attempts) + " attempts)";
  return result;
}

}  // namespace rfid_stereo_nav::core
