// The RFID reader client: inventory cycles and tag memory access over any ByteStream, through
// a codec selected by name (docs/rfid_reader_protocol.md). ROS-free; one thread at a time.
#pragma once

#include "rfid_stereo_nav/core/drivers/rfid_protocol.h"
#include "rfid_stereo_nav/core/drivers/serial_port.h"
#include "rfid_stereo_nav/core/drivers/tag_memory.h"

#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

struct RfidReaderParams
{
  /// Framing spoken on the line, one of rfidCodecNames() ("rsn_v1", provisional).
  std::string codec = RsnV1Codec::kName;
  /// Antenna indices (0-255, distinct, 1-16 of them) interrogated by runInventory().
  std::vector<int> antennas{0};
  /// Longest wait from the inventory request to the reader's end of cycle [s].
  double cycle_timeout_s = 1.0;
  /// Longest wait for the answer to one memory read or write attempt [s].
  double memory_timeout_s = 0.5;
  /// Extra attempts of a memory read or write after a failed one (0 = a single attempt;
  /// at most 10). Inventory cycles are never repeated: a failed cycle is reported.
  int retries = 2;
  /// Read a tag's memory (readMemory()) the first time runInventory() sees it, unless the
  /// reader attached it to the report; the bytes then come with that cycle's first read of it.
  bool read_memory_on_first_sight = true;

  /// Throws ConfigError naming the bad field (and the known codecs for a bad codec name).
  void validate() const;
};

/// One tag seen by one antenna in a cycle (maps one to one onto TagRead).
struct RfidTagRead
{
  std::string tag_id;  ///< upper-case hex, as the reader reports it
  int antenna = 0;     ///< antenna index that saw the tag
  bool rssi_valid = false;
  double rssi_dbm = 0.0;  ///< signal strength [dBm]; 0 when !rssi_valid
  /// The tag's 72 memory bytes when they were read in this cycle, otherwise empty.
  std::vector<std::uint8_t> memory;
};

/// One complete inventory cycle (maps onto InventoryCycle minus the stamp and poses, which
/// the caller adds). A tag not listed for an interrogated antenna was not seen by it.
struct RfidCycle
{
  std::vector<int> antennas;       ///< antennas interrogated, in request order
  std::vector<RfidTagRead> reads;  ///< in the order the reader reported them
  double duration_s = 0.0;         ///< from the request to the end of cycle [s]
};

enum class RfidFailure
{
  kNone,
  kTimeout,          ///< no (complete) answer within the timeout
  kStreamClosed,     ///< the stream is closed or a write failed
  kIncompleteCycle,  ///< the end of cycle counts more or fewer reports than arrived
  kReaderError,      ///< the reader answered with an error status (see status)
};

/// Short lower-case name for logs ("incomplete cycle").
const char* toString(RfidFailure failure);

/// Outcome of runInventory(): the cycle, or why there is none.
struct RfidInventoryResult
{
  RfidFailure failure = RfidFailure::kNone;
  /// Complete cycle when ok(); on failure empty (a partial cycle would turn lost reports into
  /// false misses).
  RfidCycle cycle;
  int reports_received = 0;    ///< tag reports of this cycle that arrived intact
  int reports_announced = -1;  ///< count in the end of cycle (-1 when none arrived)
  std::uint16_t status = 0;    ///< reader status for kReaderError
  std::string detail;          ///< one line for logs when !ok()
  bool ok() const { return failure == RfidFailure::kNone; }
};

/// Outcome of readMemory() / writeMemory().
struct RfidMemoryResult
{
  RfidFailure failure = RfidFailure::kNone;
  std::vector<std::uint8_t> memory;  ///< readMemory(): the 72 bytes when ok()
  int attempts = 0;                  ///< attempts made (1 + retries used)
  std::uint16_t status = 0;          ///< reader status of the last error answer
  std::string detail;                ///< one line for logs when !ok()
  bool ok() const { return failure == RfidFailure::kNone; }
};

/// Diagnostics since construction, in events (not bytes unless named so).
struct RfidReaderCounters
{
  std::uint64_t cycles = 0;             ///< complete cycles returned
  std::uint64_t failed_cycles = 0;      ///< runInventory() calls that failed, any reason
  std::uint64_t timeouts = 0;           ///< cycles and memory attempts that timed out
  std::uint64_t incomplete_cycles = 0;  ///< cycles whose end-of-cycle count disagreed
  std::uint64_t stream_failures = 0;    ///< operations ended by a closed stream
  std::uint64_t reader_errors = 0;      ///< error answers (or non-zero status) received
  std::uint64_t memory_reads = 0;       ///< successful memory reads
  std::uint64_t memory_writes = 0;      ///< successful memory writes
  std::uint64_t memory_failures = 0;    ///< memory reads/writes failed after all attempts
  std::uint64_t retries = 0;            ///< repeated memory attempts
  std::uint64_t ignored_frames = 0;     ///< valid frames answering no pending request (late
                                        ///< answers, reports of antennas not interrogated)
  std::uint64_t crc_errors = 0;         ///< from the codec: frames failing their checksum
  std::uint64_t resyncs = 0;            ///< from the codec: times sync was lost
  std::uint64_t discarded_bytes = 0;    ///< from the codec [bytes]
  std::uint64_t malformed_frames = 0;   ///< from the codec: checksum right, payload wrong
};

/**
 * Talks to one reader: sends a request, waits for its answers, matches them by sequence number
 * (late or foreign frames are ignored and counted). Blocking calls, one at a time; not
 * thread-safe.
 */
class RfidReader
{
 public:
  /// Uses @p stream (not owned, must outlive the reader). Throws ConfigError for bad params.
  RfidReader(ByteStream& stream, const RfidReaderParams& params);

  /// One cycle on params().antennas within params().cycle_timeout_s.
  RfidInventoryResult runInventory();
  /**
   * One cycle on @p antennas (0-255, 1-16 of them), waiting at most @p timeout_s [s] for its
   * end. With read_memory_on_first_sight, memory reads of newly seen tags follow, each with its
   * own timeout; a failed one leaves that read's memory empty and is retried at the tag's next
   * sighting. Throws std::invalid_argument for bad antennas or a timeout <= 0.
   */
  RfidInventoryResult runInventory(const std::vector<int>& antennas, double timeout_s);

  /// Reads the 72-byte memory of @p tag_id (hex), with up to params().retries more attempts.
  /// Throws std::invalid_argument for an id that is not hex.
  RfidMemoryResult readMemory(const std::string& tag_id);
  /// Writes @p memory to @p tag_id, with retries as readMemory(); the tag's memory is read
  /// again at its next sighting. Throws std::invalid_argument for an id that is not hex.
  RfidMemoryResult writeMemory(const std::string& tag_id,
                               const std::array<std::uint8_t, kTagMemoryBytes>& memory);

  /// Forgets which tags' memory was read: every tag is read again at its next sighting.
  void forgetMemory() { memory_known_.clear(); }

  RfidReaderCounters counters() const;
  const RfidReaderParams& params() const { return params_; }
  const RfidCodec& codec() const { return *codec_; }

 private:
  using Clock = std::chrono::steady_clock;
  enum class Wait
  {
    kDone,
    kTimeout,
    kClosed,
  };

  template <class Handler>
  Wait waitFor(Clock::time_point deadline, Handler&& handler);
  bool send(const RfidMessage& request);
  RfidMemoryResult memoryOperation(RfidMessage request);
  void readNewMemories(RfidCycle& cycle);

  ByteStream& stream_;
  RfidReaderParams params_;
  std::unique_ptr<RfidCodec> codec_;
  std::deque<RfidMessage> inbox_;
  std::set<std::string> memory_known_;
  std::uint8_t next_seq_ = 1;
  RfidReaderCounters counters_;
};

}  // namespace rfid_stereo_nav::core
