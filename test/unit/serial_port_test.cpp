#include "rfid_stereo_nav/core/drivers/serial_port.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

using namespace rfid_stereo_nav::core;

TEST(SerialPort, TalksThroughAPseudoTerminalBothWays)
{
  PseudoTerminal pty;
  SerialPort port(SerialConfig{pty.path(), 38400});
  std::string error;
  ASSERT_TRUE(port.open(&error)) << error;
  const std::uint8_t out[] = {0x21, 0x00, 0xE8, 0x03};
  ASSERT_TRUE(port.write(out, sizeof(out)));
  std::uint8_t in[16];
  long got = 0;
  for (int i = 0; i < 10 && got < 4; ++i) got += pty.device().read(in + got, sizeof(in) - got, 0.2);
  ASSERT_EQ(got, 4);
  EXPECT_EQ(in[2], 0xE8);
  const std::uint8_t ack = 'O';
  ASSERT_TRUE(pty.device().write(&ack, 1));
  ASSERT_EQ(port.read(in, sizeof(in), 0.5), 1);
  EXPECT_EQ(in[0], 'O');
}

TEST(SerialPort, ReadTimesOutWithZeroBytes)
{
  PseudoTerminal pty;
  SerialPort port(SerialConfig{pty.path(), 115200});
  ASSERT_TRUE(port.open());
  std::uint8_t in[4];
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(port.read(in, sizeof(in), 0.05), 0);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(45));
}

TEST(SerialPort, DiscardInputDropsWaitingBytes)
{
  PseudoTerminal pty;
  SerialPort port(SerialConfig{pty.path(), 38400});
  ASSERT_TRUE(port.open());
  const std::uint8_t junk[] = {1, 2, 3, 4, 5};
  ASSERT_TRUE(pty.device().write(junk, sizeof(junk)));
  std::uint8_t in[8];
  ASSERT_GT(port.read(in, 1, 0.5), 0);  // wait until the bytes are there
  port.discardInput();
  EXPECT_EQ(port.read(in, sizeof(in), 0.05), 0);
}

TEST(SerialPort, MissingDevicesAndBadRatesAreReported)
{
  std::string error;
  SerialPort missing(SerialConfig{"/dev/does_not_exist", 38400});
  EXPECT_FALSE(missing.open(&error));
  EXPECT_NE(error.find("/dev/does_not_exist"), std::string::npos);
  EXPECT_FALSE(missing.isOpen());
  std::uint8_t b = 0;
  EXPECT_EQ(missing.read(&b, 1, 0.0), -1);
  EXPECT_FALSE(missing.write(&b, 1));
  PseudoTerminal pty;
  SerialPort odd(SerialConfig{pty.path(), 12345});
  EXPECT_FALSE(odd.open(&error));
  EXPECT_NE(error.find("12345"), std::string::npos);
  EXPECT_FALSE(supportedBaud(14400));
  EXPECT_TRUE(supportedBaud(38400));
}

TEST(SerialPort, ReopenAfterClose)
{
  PseudoTerminal pty;
  SerialPort port(SerialConfig{pty.path(), 38400});
  ASSERT_TRUE(port.open());
  port.close();
  EXPECT_FALSE(port.isOpen());
  ASSERT_TRUE(port.open());
  const std::uint8_t b = 0x55;
  EXPECT_TRUE(port.write(&b, 1));
}
