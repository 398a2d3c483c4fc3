// CRC-16/XMODEM (polynomial 0x1021, init 0x0000, not reflected, no final XOR).
#pragma once

#include <cstddef>
#include <cstdint>

namespace rfid_stereo_nav::core
{

/// Continues a CRC-16/XMODEM over @p size bytes; start with @p crc = 0. crc16("123456789") =
/// 0x31C3.
std::uint16_t crc16Xmodem(const std::uint8_t* data, std::size_t size, std::uint16_t crc = 0);

}  // namespace rfid_stereo_nav::core
