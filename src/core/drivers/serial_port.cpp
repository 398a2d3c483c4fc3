#include "rfid_stereo_nav/core/drivers/serial_port.h"

#include <fcntl.h>
#include <pty.h>
#include <sys/select.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rfid_stereo_nav::core
{
namespace
{

speed_t speedOf(int baud)
{
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    default:
      return 0;
  }
}

void makeRaw(int fd)
{
  termios t{};
  if (tcgetattr(fd, &t) != 0) return;
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS | PARENB);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  tcsetattr(fd, TCSANOW, &t);
}

}  // namespace

bool supportedBaud(int baud)
{
  // 14400 is a DES rate without a POSIX constant: not supported on this side.
  return speedOf(baud) != 0;
}

FdStream::FdStream(int fd) : fd_(fd) {}

FdStream::~FdStream()
{
  close();
}

void FdStream::close()
{
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void FdStream::adopt(int fd)
{
  close();
  fd_ = fd;
}

bool FdStream::write(const std::uint8_t* data, std::size_t size)
{
  std::size_t done = 0;
  while (fd_ >= 0 && done < size) {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      fd_set w;
      FD_ZERO(&w);
      FD_SET(fd_, &w);
      timeval tv{0, 100000};
      if (select(fd_ + 1, nullptr, &w, nullptr, &tv) <= 0) return false;
    } else {
      return false;
    }
  }
  return fd_ >= 0 && done == size;
}

long FdStream::read(std::uint8_t* data, std::size_t max, double timeout_s)
{
  if (fd_ < 0) return -1;
  fd_set r;
  FD_ZERO(&r);
  FD_SET(fd_, &r);
  const double t = std::max(0.0, timeout_s);
  timeval tv{static_cast<time_t>(t), static_cast<suseconds_t>((t - std::floor(t)) * 1e6)};
  const int ready = select(fd_ + 1, &r, nullptr, nullptr, &tv);
  if (ready < 0) return errno == EINTR ? 0 : -1;
  if (ready == 0) return 0;
  const ssize_t n = ::read(fd_, data, max);
  if (n > 0) return static_cast<long>(n);
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
  // 0 bytes from a readable descriptor: the other end hung up (cable pulled, pty closed).
  return -1;
}

void FdStream::discardInput()
{
  if (fd_ < 0) return;
  // The descriptors are non-blocking: reading until EAGAIN drains what has arrived, in one
  // system call when nothing is waiting (this runs before every command of the drivers).
  std::uint8_t sink[256];
  while (::read(fd_, sink, sizeof(sink)) > 0) {
  }
}

SerialPort::SerialPort(SerialConfig config) : config_(std::move(config)) {}

bool SerialPort::open(std::string* error)
{
  close();
  const speed_t speed = speedOf(config_.baud);
  if (speed == 0) {
    if (error) *error = "unsupported baud rate " + std::to_string(config_.baud);
    return false;
  }
  const int fd = ::open(config_.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    if (error) *error = config_.device + ": " + std::strerror(errno);
    return false;
  }
  termios t{};
  if (tcgetattr(fd, &t) != 0) {
    if (error) *error = config_.device + ": not a terminal: " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  makeRaw(fd);
  tcgetattr(fd, &t);
  cfsetispeed(&t, speed);
  cfsetospeed(&t, speed);
  tcsetattr(fd, TCSANOW, &t);
  tcflush(fd, TCIOFLUSH);
  adopt(fd);
  return true;
}

PseudoTerminal::PseudoTerminal()
{
  int master = -1;
  char name[128] = {0};
  if (openpty(&master, &slave_fd_, name, nullptr, nullptr) != 0) {
    throw std::runtime_error(std::string("openpty: ") + std::strerror(errno));
  }
  makeRaw(master);
  makeRaw(slave_fd_);
  fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
  slave_path_ = name;
  master_.adopt(master);
}

PseudoTerminal::~PseudoTerminal()
{
  if (slave_fd_ >= 0) ::close(slave_fd_);
}

}  // namespace rfid_stereo_nav::core
