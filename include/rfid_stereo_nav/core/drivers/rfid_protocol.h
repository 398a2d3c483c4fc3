// The RFID reader's serial codec: messages in a framing-neutral form, an abstract codec (bytes
// in, messages out; messages in, frames out) and the provisional framing "rsn_v1"
// (docs/rfid_reader_protocol.md). Pure: no I/O, no clock, no ROS.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// What a frame means, whatever the framing. Requests go host -> reader; the rest reader -> host.
enum class RfidMessageType : std::uint8_t
{
  kInventoryRequest,    ///< host: run one inventory cycle on the listed antennas
  kReadMemoryRequest,   ///< host: read the 72-byte memory of one tag
  kWriteMemoryRequest,  ///< host: write the 72-byte memory of one tag
  kTagReport,           ///< reader: one tag seen by one antenna in the current cycle
  kCycleEnd,            ///< reader: the cycle is over; how many tag reports it sent
  kMemoryData,          ///< reader: the memory asked for by a read request
  kWriteDone,           ///< reader: a write request succeeded
  kError,               ///< reader: a request failed (status says why)
};

/// Short lower-case name for logs ("tag report").
const char* toString(RfidMessageType type);

/// Reader status codes, framing-neutral (rsn_v1 carries them verbatim; a codec for another
/// framing maps its own codes onto these).
enum class RfidStatus : std::uint16_t
{
  kOk = 0x0000,
  kBadRequest = 0x0100,   ///< the request is understood but cannot be done (antenna not fitted)
  kTagNotFound = 0x0400,  ///< the tag did not answer (out of range)
  kWriteFailed = 0x0401,  ///< the tag answered but its memory was not written
};

/// Human-readable name of a status code ("0x0400 tag not found", "0x1234 unknown").
std::string describeRfidStatus(std::uint16_t status);

/**
 * One decoded (or to be encoded) message. Only the fields listed for its type are meaningful;
 * the others keep their defaults (which is also what the parser leaves in them, so two
 * messages compare equal exactly when they say the same thing).
 */
struct RfidMessage
{
  RfidMessageType type = RfidMessageType::kError;
  /// Every message: the request's sequence number 0-255; the reader echoes it in every frame
  /// answering that request, so late answers to an earlier request can be told apart.
  std::uint8_t seq = 0;
  /// Reader messages: 0 (RfidStatus::kOk) on success; kError: non-zero.
  std::uint16_t status = 0;
  /// kInventoryRequest: antenna indices 0-255 to interrogate, in order (1-16 of them).
  std::vector<int> antennas;
  /// kTagReport, kRead/WriteMemoryRequest, kMemoryData, kWriteDone: tag id as upper-case hex,
  /// two digits per id byte ("E2003412AB"), 1 to kRfidMaxTagIdBytes bytes.
  std::string tag_id;
  /// kTagReport: the antenna that saw the tag (0-255).
  int antenna = 0;
  /// kTagReport: whether the reader gave a signal strength.
  bool rssi_valid = false;
  /// kTagReport: signal strength [dBm], -128 to 127, 1 dB resolution; 0 when !rssi_valid.
  int rssi_dbm = 0;
  /// kTagReport: the tag's 72 memory bytes when the reader attached them, else empty.
  /// kWriteMemoryRequest, kMemoryData: exactly 72 bytes.
  std::vector<std::uint8_t> memory;
  /// kCycleEnd: number of tag reports the reader sent in the cycle (0-65535).
  int tag_count = 0;
  /// kError: the type of the request that failed (one of the three request types).
  RfidMessageType failed_request = RfidMessageType::kInventoryRequest;

  bool operator==(const RfidMessage& other) const;
  bool operator!=(const RfidMessage& other) const { return !(*this == other); }
};

/// Longest tag id the messages carry [bytes].
constexpr std::size_t kRfidMaxTagIdBytes = 32;
/// Most antennas one inventory request may list.
constexpr std::size_t kRfidMaxAntennasPerRequest = 16;

/// Upper-case hex of @p size bytes ("0A1B"); "" for none.
std::string tagIdToHex(const std::uint8_t* data, std::size_t size);
/// Parses hex (either case, two digits per byte, no separators) into @p bytes; false (and
/// @p bytes unchanged) for an odd length or a non-hex character.
bool tagIdFromHex(const std::string& hex, std::vector<std::uint8_t>& bytes);
/// True for a non-empty upper-case hex id of at most kRfidMaxTagIdBytes bytes.
bool isCanonicalTagId(const std::string& tag_id);

/// What the parser has seen since construction or the last resetStats(), in bytes or frames.
struct RfidCodecStats
{
  std::uint64_t frames = 0;            ///< frames accepted (one message each)
  std::uint64_t crc_errors = 0;        ///< complete candidate frames whose checksum failed
  std::uint64_t bad_headers = 0;       ///< frame starts with an unknown opcode or a length out
                                       ///< of range for it (e.g. oversized)
  std::uint64_t malformed_frames = 0;  ///< checksum right but payload not valid for the opcode
  std::uint64_t discarded_bytes = 0;   ///< bytes dropped as not part of an accepted frame
  std::uint64_t resyncs = 0;           ///< times the parser lost sync (runs of discarded bytes)

  bool operator==(const RfidCodecStats& other) const;
};

/**
 * A reader framing: encodes messages into frames and parses a byte stream into messages. The
 * same class serves the host (client) and the device (simulator) side. Holds only the state of
 * a partial frame: feeding any chunking of the same bytes gives the same messages and stats.
 * Not thread-safe.
 */
class RfidCodec
{
 public:
  virtual ~RfidCodec() = default;
  /// The name makeRfidCodec() knows this codec by.
  virtual std::string name() const = 0;
  /// One complete frame for @p message. Throws std::invalid_argument for a message the framing
  /// cannot carry (id not hex or too long, memory not 72 bytes, values out of range).
  virtual std::vector<std::uint8_t> encode(const RfidMessage& message) const = 0;
  /// Parses @p size more bytes; appends every message completed by them to @p messages.
  /// Never throws; memory held is bounded by maxFrameBytes() whatever the input.
  virtual void feed(const std::uint8_t* data, std::size_t size,
                    std::vector<RfidMessage>& messages) = 0;
  /// Drops a partial frame (the stats are kept).
  virtual void reset() = 0;
  /// Bytes held waiting for the rest of a frame (at most maxFrameBytes()).
  virtual std::size_t pendingBytes() const = 0;
  /// Size of the largest frame of this framing [bytes].
  virtual std::size_t maxFrameBytes() const = 0;
  virtual const RfidCodecStats& stats() const = 0;
  virtual void resetStats() = 0;
};

/**
 * The provisional framing rsn_v1 (modelled on ThingMagic Mercury; the Kenwood S1500/00 framing
 * is not public): `0xFF | length | opcode | [status hi, status lo] | data | CRC hi | CRC lo`.
 * `length` counts the data bytes only; reader frames (opcode bit 7 set) carry the status;
 * the CRC is CRC-16/XMODEM over length..data. Byte layouts: docs/rfid_reader_protocol.md.
 */
class RsnV1Codec final : public RfidCodec
{
 public:
  static constexpr const char* kName = "rsn_v1";

  std::string name() const override { return kName; }
  std::vector<std::uint8_t> encode(const RfidMessage& message) const override;
  void feed(const std::uint8_t* data, std::size_t size,
            std::vector<RfidMessage>& messages) override;
  void reset() override;
  std::size_t pendingBytes() const override { return buffer_.size(); }
  std::size_t maxFrameBytes() const override;
  const RfidCodecStats& stats() const override { return stats_; }
  void resetStats() override { stats_ = RfidCodecStats{}; }

 private:
  void process(std::vector<RfidMessage>& messages);
  void discard(std::size_t count);

  std::vector<std::uint8_t> buffer_;
  RfidCodecStats stats_;
  bool discarding_ = false;
};

/// Names makeRfidCodec() accepts.
std::vector<std::string> rfidCodecNames();

/// A new codec for @p name (see rfidCodecNames()); throws ConfigError naming the known names
/// for an unknown one.
std::unique_ptr<RfidCodec> makeRfidCodec(const std::string& name);

}  // namespace rfid_stereo_nav::core
