#include "rfid_stereo_nav/core/rfid/cycle_csv.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace rfid_stereo_nav::core
{
namespace
{

std::vector<std::string> splitCsv(const std::string& line)
{
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) {
    f.erase(0, f.find_first_not_of(" \t\r"));
    f.erase(f.find_last_not_of(" \t\r") + 1);
    fields.push_back(f);
  }
  return fields;
}

double parseNumber(const std::string& text, const std::string& where)
{
  // strtod accepts "nan" and "inf": those are the tracker's to count, not a syntax error.
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw ConfigError(where + ": '" + text + "' is not a number");
  return v;
}

}  // namespace

std::vector<InventoryCycle> readCyclesCsv(std::istream& in, const std::string& source)
{
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(source + ": empty, expected a header line");
  const std::vector<std::string> header = splitCsv(line);
  const std::vector<std::string> expected{"t", "x", "y", "yaw", "tag_id", "seen"};
  if (header != expected) {
    throw ConfigError(source + ": line 1: header must be 't,x,y,yaw,tag_id,seen'");
  }
  std::vector<InventoryCycle> cycles;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = source + ": line " + std::to_string(line_no);
    const std::vector<std::string> f = splitCsv(line);
    if (f.size() != 6)
      throw ConfigError(where + ": expected 6 fields, got " + std::to_string(f.size()));
    const double t = parseNumber(f[0], where);
    const mrpt::math::TPose2D pose(parseNumber(f[1], where), parseNumber(f[2], where),
                                   parseNumber(f[3], where));
    if (f[5] != "0" && f[5] != "1") throw ConfigError(where + ": seen must be 0 or 1");
    // Same stamp as the previous row (NaN included, bit for bit): the same cycle.
    const bool same = !cycles.empty() && (cycles.back().stamp_s == t ||
                                          (std::isnan(t) && std::isnan(cycles.back().stamp_s)));
    if (!same) {
      InventoryCycle c;
      c.stamp_s = t;
      c.antennas.push_back(CycleAntenna{0, pose});
      cycles.push_back(c);
    }
    if (f[5] == "1") {
      TagRead r;
      r.tag_id = f[4];
      r.antenna = 0;
      cycles.back().reads.push_back(r);
    }
  }
  return cycles;
}

void writeCyclesCsv(std::ostream& out, const std::vector<InventoryCycle>& cycles,
                    const std::vector<std::string>& tag_ids)
{
  out << "t,x,y,yaw,tag_id,seen\n" << std::setprecision(9);
  for (const InventoryCycle& c : cycles) {
    if (c.antennas.empty()) continue;
    const mrpt::math::TPose2D& p = c.antennas.front().pose_in_map;
    for (const std::string& id : tag_ids) {
      const bool seen = std::any_of(c.reads.begin(), c.reads.end(),
                                    [&](const TagRead& r) { return r.tag_id == id; });
      out << c.stamp_s << ',' << p.x << ',' << p.y << ',' << p.phi << ',' << id << ','
          << (seen ? 1 : 0) << '\n';
    }
  }
}

}  // namespace rfid_stereo_nav::core
