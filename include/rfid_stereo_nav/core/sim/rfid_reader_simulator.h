// The device side of the RFID reader: answers the host's requests in the same codec over a
// ByteStream (e.g. PseudoTerminal::device()), with a scene callback deciding which tags each
// antenna sees, stored tag memories, and fault injection for tests. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/drivers/rfid_protocol.h"
#include "rfid_stereo_nav/core/drivers/serial_port.h"
#include "rfid_stereo_nav/core/drivers/tag_memory.h"

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// One tag an antenna sees in one cycle.
struct RfidSighting
{
  std::string tag_id;  ///< hex, either case (sent upper-case)
  bool rssi_valid = true;
  /// Signal strength [dBm]; rounded to 1 dB and clamped to -128..127 on the wire.
  double rssi_dbm = -60.0;
};

/// Which tags antenna @p antenna sees in the cycle being answered (called once per requested
/// antenna, in request order, from the thread running serve()).
using RfidSceneCallback = std::function<std::vector<RfidSighting>(int antenna)>;

struct RfidReaderSimulatorParams
{
  /// Framing spoken, one of rfidCodecNames().
  std::string codec = RsnV1Codec::kName;
  /// Antennas the simulated reader has (0-255); requests for others get kBadRequest.
  std::vector<int> fitted_antennas{0, 1};
  /// Attach each tag's 72 memory bytes to its tag reports.
  bool report_memory_in_inventory = false;

  /// Throws ConfigError naming the bad field.
  void validate() const;
};

/// What the simulator did, in frames or requests, since construction.
struct RfidSimulatorCounters
{
  std::uint64_t requests = 0;          ///< requests decoded (answered or not)
  std::uint64_t inventories = 0;       ///< inventory cycles answered
  std::uint64_t tag_reports = 0;       ///< tag reports sent
  std::uint64_t memory_reads = 0;      ///< memory data answers sent
  std::uint64_t memory_writes = 0;     ///< writes stored
  std::uint64_t errors_sent = 0;       ///< error answers sent
  std::uint64_t ignored_silent = 0;    ///< requests not answered because silent
  std::uint64_t bad_sightings = 0;     ///< scene sightings with an id that is not hex
  std::uint64_t frames_corrupted = 0;  ///< fault injection: frames sent with a bad CRC
  std::uint64_t reports_dropped = 0;   ///< fault injection: tag reports not sent
  std::uint64_t garbage_bytes = 0;     ///< fault injection: garbage bytes sent
  RfidCodecStats codec;                ///< parser stats of the host's bytes
};

/**
 * A simulated reader. Answers an inventory request with one tag report per (tag, antenna) the
 * scene says is seen, then an end of cycle counting them. Serves and stores each tag's 72-byte
 * memory: a tag with stored memory, or seen by the scene at least once, is known (blank memory,
 * 72 zero bytes, until written); reads and writes of unknown tags answer kTagNotFound.
 * All methods are thread-safe, so a test may inject faults while serve() runs in another thread.
 */
class RfidReaderSimulator
{
 public:
  /// Throws ConfigError for bad params.
  explicit RfidReaderSimulator(const RfidReaderSimulatorParams& params = {});

  /// Sets the scene (an empty callback: no tag is seen).
  void setScene(RfidSceneCallback scene);
  /// Stores @p memory for @p tag_id (hex). Throws std::invalid_argument for an id not hex.
  void setTagMemory(const std::string& tag_id,
                    const std::array<std::uint8_t, kTagMemoryBytes>& memory);
  /// The stored memory of @p tag_id, if any.
  std::optional<std::array<std::uint8_t, kTagMemoryBytes>> tagMemory(
      const std::string& tag_id) const;

  /// Fault: the next @p frames frames go out with a wrong CRC.
  void corruptNextFrames(int frames = 1);
  /// Fault: @p bytes are sent just before the next frame.
  void insertGarbage(std::vector<std::uint8_t> bytes);
  /// Fault: the next @p reports tag reports are not sent (the end of cycle still counts them).
  void dropNextTagReports(int reports = 1);
  /// Fault: while silent, requests are read and dropped without an answer.
  void setSilent(bool silent);

  /**
   * Reads and answers whatever arrives on @p stream for @p timeout_s [s] (the whole window:
   * it returns early only when the stream closes). Returns the requests decoded, or -1 when
   * the stream is closed or failed.
   */
  int serve(ByteStream& stream, double timeout_s);

  RfidSimulatorCounters counters() const;
  const RfidReaderSimulatorParams& params() const { return params_; }

 private:
  using Memory = std::array<std::uint8_t, kTagMemoryBytes>;

  void handle(ByteStream& stream, const RfidMessage& request);
  void answerInventory(ByteStream& stream, const RfidMessage& request);
  void answerMemory(ByteStream& stream, const RfidMessage& request);
  // These three expect mutex_ held.
  void sendError(ByteStream& stream, const RfidMessage& request, RfidStatus status);
  void send(ByteStream& stream, const RfidMessage& message);
  Memory memoryOf(const std::string& tag_id) const;

  RfidReaderSimulatorParams params_;
  mutable std::mutex mutex_;  // guards everything below
  std::unique_ptr<RfidCodec> codec_;
  RfidSceneCallback scene_;
  std::map<std::string, Memory> memories_;
  std::set<std::string> seen_;
  int corrupt_frames_ = 0;
  std::vector<std::uint8_t> garbage_;
  int drop_reports_ = 0;
  bool silent_ = false;
  RfidSimulatorCounters counters_;
};

}  // namespace rfid_stereo_nav::core
