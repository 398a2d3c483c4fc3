// tag_memory: encodes a YAML tag description into the 72-byte tag memory layout
// (docs/tag_memory.md) and decodes such memory back to YAML.
//
//   tag_memory encode --yaml desc.yaml [--out file.bin | --hex]   (default: --hex to stdout)
//   tag_memory decode (--in file.bin | --hex HEX)
//
// The YAML keys are those of maps/tag_registry.yaml entries (core::readTagDescription).
// Exit status: 0 done, 1 bad input (YAML error, memory that does not decode), 2 bad usage.

#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/drivers/rfid_protocol.h"
#include "rfid_stereo_nav/core/drivers/tag_registry.h"

#include <array>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

const char* const kUsage =
    "usage: tag_memory encode --yaml desc.yaml [--out file.bin | --hex]\n"
    "       tag_memory decode (--in file.bin | --hex HEX)\n";

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "tag_memory: " << why << "\n" << kUsage;
  std::exit(2);
}

[[noreturn]] void failed(const std::string& why)
{
  std::cerr << "tag_memory: " << why << "\n";
  std::exit(1);
}

struct Options
{
  std::string yaml, out, in, hex_in;
  bool hex_out = false;
};

Options parse(int argc, char** argv, bool encode)
{
  Options o;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (encode && a == "--yaml") {
      o.yaml = value();
    } else if (encode && a == "--out") {
      o.out = value();
    } else if (encode && a == "--hex") {
      o.hex_out = true;
    } else if (!encode && a == "--in") {
      o.in = value();
    } else if (!encode && a == "--hex") {
      o.hex_in = value();
    } else {
      usage("unknown option '" + a + "'");
    }
  }
  return o;
}

int encode(const Options& o)
{
  if (o.yaml.empty()) usage("encode needs --yaml FILE");
  if (!o.out.empty() && o.hex_out) usage("give --out or --hex, not both");
  std::array<std::uint8_t, kTagMemoryBytes> memory{};
  try {
    const YamlParams p = YamlParams::loadFile(o.yaml);
    memory = encodeTagMemory(readTagDescription(p));
  } catch (const ConfigError& e) {
    failed(e.what());
  }
  if (o.out.empty()) {
    std::cout << tagIdToHex(memory.data(), memory.size()) << "\n";
    return 0;
  }
  std::ofstream file(o.out, std::ios::binary);
  file.write(reinterpret_cast<const char*>(memory.data()),
             static_cast<std::streamsize>(memory.size()));
  if (!file.good()) failed(o.out + ": cannot write the file");
  return 0;
}

int decode(const Options& o)
{
  if (o.in.empty() == o.hex_in.empty()) usage("decode needs exactly one of --in FILE, --hex HEX");
  std::vector<std::uint8_t> bytes;
  if (!o.in.empty()) {
    std::ifstream file(o.in, std::ios::binary);
    if (!file) failed(o.in + ": cannot open the file");
    // One byte more than a tag holds is enough to report a wrong size without reading a huge
    // file given by mistake.
    std::vector<char> buffer(kTagMemoryBytes + 1);
    file.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    bytes.assign(buffer.begin(), buffer.begin() + file.gcount());
  } else {
    std::string digits;
    for (char c : o.hex_in) {
      if (!std::isspace(static_cast<unsigned char>(c))) digits.push_back(c);
    }
    if (!tagIdFromHex(digits, bytes))
      failed("--hex: not hex (two digits per byte; spaces allowed)");
  }
  TagDescription d;
  const TagMemoryStatus status = decodeTagMemory(bytes, d);
  if (status != TagMemoryStatus::kOk) {
    failed(std::string("cannot decode the memory: ") + toString(status) + " (" +
           std::to_string(bytes.size()) + " bytes)");
  }
  std::cout << tagDescriptionToYaml(d);
  return 0;
}

}  // namespace

int main(int argc, char** argv)
{
  if (argc < 2) usage("missing command");
  const std::string command = argv[1];
  if (command == "encode") return encode(parse(argc, argv, true));
  if (command == "decode") return decode(parse(argc, argv, false));
  if (command == "-h" || command == "--help") {
    std::cout << kUsage;
    return 0;
  }
  usage("unknown command '" + command + "'");
}
