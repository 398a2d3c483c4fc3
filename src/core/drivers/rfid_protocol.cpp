#include "rfid_stereo_nav/core/drivers/rfid_protocol.h"

#include "rfid_stereo_nav/core/common/crc16.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace rfid_stereo_nav::core
{
namespace
{

constexpr std::uint8_t kHeader = 0xFF;
constexpr std::size_t kMemoryBytes = 72;

// rsn_v1 opcodes (docs/rfid_reader_protocol.md). Bit 7 marks reader frames, which carry the
// status word: a frame is decodable without knowing which side sent it.
constexpr std::uint8_t kOpInventory = 0x22;
constexpr std::uint8_t kOpWriteMemory = 0x24;
constexpr std::uint8_t kOpReadMemory = 0x28;
constexpr std::uint8_t kOpTagReport = 0xA2;
constexpr std::uint8_t kOpCycleEnd = 0xA3;
constexpr std::uint8_t kOpWriteDone = 0xA4;
constexpr std::uint8_t kOpMemoryData = 0xA8;
constexpr std::uint8_t kOpError = 0xEE;

constexpr std::uint8_t kFlagRssi = 0x01;
constexpr std::uint8_t kFlagMemory = 0x02;

struct OpSpec
{
  std::uint8_t opcode;
  RfidMessageType type;
  std::size_t min_data, max_data;  // [bytes], checked on the header so resync is fast
};

constexpr std::size_t kId = kRfidMaxTagIdBytes;
constexpr OpSpec kOps[] = {
    {kOpInventory, RfidMessageType::kInventoryRequest, 3, 2 + kRfidMaxAntennasPerRequest},
    {kOpReadMemory, RfidMessageType::kReadMemoryRequest, 3, 2 + kId},
    {kOpWriteMemory, RfidMessageType::kWriteMemoryRequest, 3 + kMemoryBytes,
     2 + kId + kMemoryBytes},
    {kOpTagReport, RfidMessageType::kTagReport, 6, 5 + kId + kMemoryBytes},
    {kOpCycleEnd, RfidMessageType::kCycleEnd, 3, 3},
    {kOpMemoryData, RfidMessageType::kMemoryData, 3 + kMemoryBytes, 2 + kId + kMemoryBytes},
    {kOpWriteDone, RfidMessageType::kWriteDone, 3, 2 + kId},
    {kOpError, RfidMessageType::kError, 2, 2},
};

const OpSpec* specOfOpcode(std::uint8_t opcode)
{
  for (const OpSpec& s : kOps) {
    if (s.opcode == opcode) return &s;
  }
  return nullptr;
}

const OpSpec& specOfType(RfidMessageType type)
{
  for (const OpSpec& s : kOps) {
    if (s.type == type) return s;
  }
  throw std::invalid_argument("rsn_v1: unknown message type");
}

bool isReaderOpcode(std::uint8_t opcode)
{
  return (opcode & 0x80) != 0;
}

bool isRequest(RfidMessageType type)
{
  return type == RfidMessageType::kInventoryRequest ||
         type == RfidMessageType::kReadMemoryRequest ||
         type == RfidMessageType::kWriteMemoryRequest;
}

std::size_t maxDataBytes()
{
  std::size_t m = 0;
  for (const OpSpec& s : kOps) m = std::max(m, s.max_data);
  return m;
}

int hexValue(char c)
{
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

void putTagId(std::vector<std::uint8_t>& data, const std::string& tag_id)
{
  std::vector<std::uint8_t> id;
  if (!tagIdFromHex(tag_id, id) || id.empty() || id.size() > kRfidMaxTagIdBytes) {
    throw std::invalid_argument("rsn_v1: tag id '" + tag_id + "' is not 1-" +
                                std::to_string(kRfidMaxTagIdBytes) + " bytes of hex");
  }
  data.push_back(static_cast<std::uint8_t>(id.size()));
  data.insert(data.end(), id.begin(), id.end());
}

void putMemory(std::vector<std::uint8_t>& data, const std::vector<std::uint8_t>& memory)
{
  if (memory.size() != kMemoryBytes) {
    throw std::invalid_argument("rsn_v1: tag memory must be 72 bytes, not " +
                                std::to_string(memory.size()));
  }
  data.insert(data.end(), memory.begin(), memory.end());
}

// Reads "id_len, id" at @p at; false when it does not fit in @p size or is empty/too long.
bool getTagId(const std::uint8_t* data, std::size_t size, std::size_t& at, std::string& tag_id)
{
  if (at >= size) return false;
  const std::size_t n = data[at];
  if (n == 0 || n > kRfidMaxTagIdBytes || at + 1 + n > size) return false;
  tag_id = tagIdToHex(data + at + 1, n);
  at += 1 + n;
  return true;
}

bool getMemory(const std::uint8_t* data, std::size_t size, std::size_t& at,
               std::vector<std::uint8_t>& memory)
{
  if (at + kMemoryBytes > size) return false;
  memory.assign(data + at, data + at + kMemoryBytes);
  at += kMemoryBytes;
  return true;
}

// Decodes the data of one checksummed frame; false when the payload does not fit the opcode.
// Only the canonical form is accepted (reserved bits clear, RSSI byte 0 without the RSSI
// flag), so encode(decode(frame)) reproduces the frame byte for byte.
bool decodeData(const OpSpec& spec, std::uint16_t status, const std::uint8_t* d, std::size_t n,
                RfidMessage& m)
{
  m.type = spec.type;
  m.status = status;
  m.seq = d[0];
  std::size_t at = 1;
  switch (spec.type) {
    case RfidMessageType::kInventoryRequest: {
      const std::size_t count = d[1];
      if (count == 0 || n != 2 + count) return false;
      for (std::size_t i = 0; i < count; ++i) m.antennas.push_back(d[2 + i]);
      return true;
    }
    case RfidMessageType::kReadMemoryRequest:
    case RfidMessageType::kWriteDone:
      return getTagId(d, n, at, m.tag_id) && at == n;
    case RfidMessageType::kWriteMemoryRequest:
    case RfidMessageType::kMemoryData:
      return getTagId(d, n, at, m.tag_id) && getMemory(d, n, at, m.memory) && at == n;
    case RfidMessageType::kTagReport: {
      m.antenna = d[1];
      const std::uint8_t flags = d[2];
      if ((flags & ~(kFlagRssi | kFlagMemory)) != 0) return false;
      m.rssi_valid = (flags & kFlagRssi) != 0;
      m.rssi_dbm = static_cast<std::int8_t>(d[3]);
      if (!m.rssi_valid && m.rssi_dbm != 0) return false;
      at = 4;
      if (!getTagId(d, n, at, m.tag_id)) return false;
      if ((flags & kFlagMemory) != 0 && !getMemory(d, n, at, m.memory)) return false;
      return at == n;
    }
    case RfidMessageType::kCycleEnd:
      m.tag_count = (d[1] << 8) | d[2];
      return true;
    case RfidMessageType::kError: {
      const OpSpec* failed = specOfOpcode(d[1]);
      if (status == 0 || failed == nullptr || !isRequest(failed->type)) return false;
      m.failed_request = failed->type;
      return true;
    }
  }
  return false;
}

}  // namespace

const char* toString(RfidMessageType type)
{
  switch (type) {
    case RfidMessageType::kInventoryRequest:
      return "inventory request";
    case RfidMessageType::kReadMemoryRequest:
      return "read memory request";
    case RfidMessageType::kWriteMemoryRequest:
      return "write memory request";
    case RfidMessageType::kTagReport:
      return "tag report";
    case RfidMessageType::kCycleEnd:
      return "end of cycle";
    case RfidMessageType::kMemoryData:
      return "memory data";
    case RfidMessageType::kWriteDone:
      return "write done";
    case RfidMessageType::kError:
      return "error";
  }
  return "?";
}

std::string describeRfidStatus(std::uint16_t status)
{
  char code[8];
  std::snprintf(code, sizeof(code), "0x%04X", status);
  switch (static_cast<RfidStatus>(status)) {
    case RfidStatus::kOk:
      return std::string(code) + " ok";
    case RfidStatus::kBadRequest:
      return std::string(code) + " bad request";
    case RfidStatus::kTagNotFound:
      return std::string(code) + " tag not found";
    case RfidStatus::kWriteFailed:
      return std::string(code) + " write failed";
  }
  return std::string(code) + " unknown";
}

bool RfidMessage::operator==(const RfidMessage& o) const
{
  return type == o.type && seq == o.seq && status == o.status && antennas == o.antennas &&
         tag_id == o.tag_id && antenna == o.antenna && rssi_valid == o.rssi_valid &&
         rssi_dbm == o.rssi_dbm && memory == o.memory && tag_count == o.tag_count &&
         failed_request == o.failed_request;
}

bool RfidCodecStats::operator==(const RfidCodecStats& o) const
{
  return frames == o.frames && crc_errors == o.crc_errors && bad_headers == o.bad_headers &&
         malformed_frames == o.malformed_frames && discarded_bytes == o.discarded_bytes &&
         resyncs == o.resyncs;
}

std::string tagIdToHex(const std::uint8_t* data, std::size_t size)
{
  static const char* const kDigits = "0123456789ABCDEF";
  std::string out;
  out.reserve(2 * size);
  for (std::size_t i = 0; i < size; ++i) {
    out.push_back(kDigits[data[i] >> 4]);
    out.push_back(kDigits[data[i] & 0x0F]);
  }
  return out;
}

bool tagIdFromHex(const std::string& hex, std::vector<std::uint8_t>& bytes)
{
  if (hex.size() % 2 != 0) return false;
  std::vector<std::uint8_t> out;
  out.reserve(hex.size() / 2);
  for (std::size_t i = 0; i < hex.size(); i += 2) {
    const int hi = hexValue(hex[i]), lo = hexValue(hex[i + 1]);
    if (hi < 0 || lo < 0) return false;
    out.push_back(static_cast<std::uint8_t>((hi << 4) | lo));
  }
  bytes = std::move(out);
  return true;
}

bool isCanonicalTagId(const std::string& tag_id)
{
  std::vector<std::uint8_t> bytes;
  return tagIdFromHex(tag_id, bytes) && !bytes.empty() && bytes.size() <= kRfidMaxTagIdBytes &&
         tagIdToHex(bytes.data(), bytes.size()) == tag_id;
}

std::vector<std::uint8_t> RsnV1Codec::encode(const RfidMessage& m) const
{
  const OpSpec& spec = specOfType(m.type);
  std::vector<std::uint8_t> data{m.seq};
  switch (m.type) {
    case RfidMessageType::kInventoryRequest:
      if (m.antennas.empty() || m.antennas.size() > kRfidMaxAntennasPerRequest) {
        throw std::invalid_argument("rsn_v1: an inventory request lists 1-16 antennas");
      }
      data.push_back(static_cast<std::uint8_t>(m.antennas.size()));
      for (int a : m.antennas) {
        if (a < 0 || a > 255) throw std::invalid_argument("rsn_v1: antenna index not in 0-255");
        data.push_back(static_cast<std::uint8_t>(a));
      }
      break;
    case RfidMessageType::kReadMemoryRequest:
    case RfidMessageType::kWriteDone:
      putTagId(data, m.tag_id);
      break;
    case RfidMessageType::kWriteMemoryRequest:
    case RfidMessageType::kMemoryData:
      putTagId(data, m.tag_id);
      putMemory(data, m.memory);
      break;
    case RfidMessageType::kTagReport: {
      if (m.antenna < 0 || m.antenna > 255) {
        throw std::invalid_argument("rsn_v1: antenna index not in 0-255");
      }
      if (m.rssi_dbm < -128 || m.rssi_dbm > 127) {
        throw std::invalid_argument("rsn_v1: rssi not in -128..127 dBm");
      }
      data.push_back(static_cast<std::uint8_t>(m.antenna));
      data.push_back(static_cast<std::uint8_t>((m.rssi_valid ? kFlagRssi : 0) |
                                               (m.memory.empty() ? 0 : kFlagMemory)));
      data.push_back(static_cast<std::uint8_t>(m.rssi_valid ? m.rssi_dbm : 0));
      putTagId(data, m.tag_id);
      if (!m.memory.empty()) putMemory(data, m.memory);
      break;
    }
    case RfidMessageType::kCycleEnd:
      if (m.tag_count < 0 || m.tag_count > 0xFFFF) {
        throw std::invalid_argument("rsn_v1: tag count not in 0-65535");
      }
      data.push_back(static_cast<std::uint8_t>(m.tag_count >> 8));
      data.push_back(static_cast<std::uint8_t>(m.tag_count & 0xFF));
      break;
    case RfidMessageType::kError:
      if (m.status == 0) throw std::invalid_argument("rsn_v1: an error needs a non-zero status");
      if (!isRequest(m.failed_request)) {
        throw std::invalid_argument("rsn_v1: an error answers a request type");
      }
      data.push_back(specOfType(m.failed_request).opcode);
      break;
  }

  std::vector<std::uint8_t> frame{kHeader, static_cast<std::uint8_t>(data.size()), spec.opcode};
  if (isReaderOpcode(spec.opcode)) {
    frame.push_back(static_cast<std::uint8_t>(m.status >> 8));
    frame.push_back(static_cast<std::uint8_t>(m.status & 0xFF));
  }
  frame.insert(frame.end(), data.begin(), data.end());
  const std::uint16_t crc = crc16Xmodem(frame.data() + 1, frame.size() - 1);
  frame.push_back(static_cast<std::uint8_t>(crc >> 8));
  frame.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  return frame;
}

std::size_t RsnV1Codec::maxFrameBytes() const
{
  return 3 + 2 + maxDataBytes() + 2;
}

void RsnV1Codec::feed(const std::uint8_t* data, std::size_t size,
                      std::vector<RfidMessage>& messages)
{
  // Appending at most one frame's worth before parsing keeps the buffer bounded however large
  // a chunk the caller hands in; a full buffer always holds a decidable candidate.
  const std::size_t cap = maxFrameBytes();
  if (buffer_.capacity() < cap) buffer_.reserve(cap);
  while (size > 0) {
    const std::size_t n = std::min(size, cap - buffer_.size());
    buffer_.insert(buffer_.end(), data, data + n);
    data += n;
    size -= n;
    process(messages);
  }
}

void RsnV1Codec::reset()
{
  if (!buffer_.empty()) discard(buffer_.size());
  discarding_ = false;
}

void RsnV1Codec::discard(std::size_t count)
{
  if (!discarding_) ++stats_.resyncs;
  discarding_ = true;
  stats_.discarded_bytes += count;
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(count));
}

void RsnV1Codec::process(std::vector<RfidMessage>& messages)
{
  while (!buffer_.empty()) {
    if (buffer_[0] != kHeader) {
      const auto next = std::find(buffer_.begin() + 1, buffer_.end(), kHeader);
      discard(static_cast<std::size_t>(next - buffer_.begin()));
      continue;
    }
    if (buffer_.size() < 3) return;
    const std::size_t length = buffer_[1];
    const OpSpec* spec = specOfOpcode(buffer_[2]);
    if (spec == nullptr || length < spec->min_data || length > spec->max_data) {
      // Dropping only the 0xFF lets a real header inside this false start be found.
      ++stats_.bad_headers;
      discard(1);
      continue;
    }
    const std::size_t status_bytes = isReaderOpcode(spec->opcode) ? 2 : 0;
    const std::size_t total = 3 + status_bytes + length + 2;
    if (buffer_.size() < total) return;
    const std::uint16_t crc = crc16Xmodem(buffer_.data() + 1, total - 3);
    if (crc != ((buffer_[total - 2] << 8) | buffer_[total - 1])) {
      ++stats_.crc_errors;
      discard(1);
      continue;
    }
    const std::uint16_t status =
        status_bytes ? static_cast<std::uint16_t>((buffer_[3] << 8) | buffer_[4]) : 0;
    RfidMessage m;
    if (!decodeData(*spec, status, buffer_.data() + 3 + status_bytes, length, m)) {
      // The checksum says these bytes were sent as one frame: skip all of it.
      ++stats_.malformed_frames;
      discard(total);
      continue;
    }
    ++stats_.frames;
    discarding_ = false;
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(total));
    messages.push_back(std::move(m));
  }
}

std::vector<std::string> rfidCodecNames()
{
  return {RsnV1Codec::kName};
}

std::unique_ptr<RfidCodec> makeRfidCodec(const std::string& name)
{
  if (name == RsnV1Codec::kName) return std::make_unique<RsnV1Codec>();
  std::string known;
  for (const std::string& n : rfidCodecNames()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("unknown RFID reader codec '" + name + "' (known: " + known + ")");
}

}  // namespace rfid_stereo_nav::core
