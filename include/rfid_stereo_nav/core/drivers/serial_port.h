// Byte streams with timeouts: a real serial line (termios, raw 8N1), a pseudo-terminal for
// tests and the simulator, or any test double. The drivers only see ByteStream.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace rfid_stereo_nav::core
{

/// A bidirectional byte stream. Not thread-safe: one user at a time.
class ByteStream
{
 public:
  virtual ~ByteStream() = default;
  /// Writes all @p size bytes; false when the stream is closed or the write fails.
  virtual bool write(const std::uint8_t* data, std::size_t size) = 0;
  /**
   * Reads up to @p max bytes, waiting at most @p timeout_s [s] for the first one.
   * Returns the number read (0 on timeout), or -1 when the stream is closed or failed.
   */
  virtual long read(std::uint8_t* data, std::size_t max, double timeout_s) = 0;
  virtual bool isOpen() const = 0;
  /// Drops whatever input is waiting (resynchronisation after an error).
  virtual void discardInput() = 0;
};

/// A ByteStream over a file descriptor it owns (closed on destruction).
class FdStream : public ByteStream
{
 public:
  explicit FdStream(int fd = -1);
  ~FdStream() override;
  FdStream(const FdStream&) = delete;
  FdStream& operator=(const FdStream&) = delete;

  bool write(const std::uint8_t* data, std::size_t size) override;
  long read(std::uint8_t* data, std::size_t max, double timeout_s) override;
  bool isOpen() const override { return fd_ >= 0; }
  void discardInput() override;
  void close();
  /// Closes the current descriptor and takes ownership of @p fd.
  void adopt(int fd);
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

struct SerialConfig
{
  std::string device;  ///< e.g. /dev/ttyUSB0, or the slave side of a pseudo-terminal
  int baud = 38400;    ///< one of 9600, 14400, 19200, 38400, 57600, 115200, 230400
};

/// A serial line in raw mode, 8 data bits, no parity, 1 stop bit, no flow control.
class SerialPort : public FdStream
{
 public:
  explicit SerialPort(SerialConfig config);
  /// Opens (or reopens) the device; on failure returns false and sets @p error.
  bool open(std::string* error = nullptr);
  const SerialConfig& config() const { return config_; }

 private:
  SerialConfig config_;
};

/// A pseudo-terminal pair: the device side (master) as a stream, and the path a driver opens
/// as if it were the serial device (the slave). Used by tests and the simulator.
class PseudoTerminal
{
 public:
  /// Throws std::runtime_error when no pseudo-terminal can be allocated.
  PseudoTerminal();
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  /// The device's end: what the simulated device reads and writes.
  FdStream& device() { return master_; }
  /// The path the driver opens (e.g. /dev/pts/7).
  const std::string& path() const { return slave_path_; }

 private:
  FdStream master_;
  int slave_fd_ = -1;  // kept open so the master does not see a hang-up between driver opens
  std::string slave_path_;
};

/// True when @p baud is a rate SerialPort supports.
bool supportedBaud(int baud);

}  // namespace rfid_stereo_nav::core
