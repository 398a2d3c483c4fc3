#include "rfid_stereo_nav/core/common/crc16.h"

namespace rfid_stereo_nav::core
{

std::uint16_t crc16Xmodem(const std::uint8_t* data, std::size_t size, std::uint16_t crc)
{
  for (std::size_t i = 0; i < size; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (static_cast<std::uint16_t>(data[i]) << 8));
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

}  // namespace rfid_stereo_nav::core
