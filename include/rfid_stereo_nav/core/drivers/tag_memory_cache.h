// Keeps the memory bytes the reader read and attaches them again to later reads of the same
// tag now and then, so that a listener that started late (or restarted) still learns what
// each tag is, without another memory read on the line.
#pragma once

#include "rfid_stereo_nav/core/drivers/rfid_reader.h"

#include <map>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

class TagMemoryCache
{
 public:
  /// Memory is attached again to a tag's first read in a cycle once @p repeat_s [s] have passed
  /// since it was last attached; at most @p max_tags tags are remembered (oldest dropped).
  explicit TagMemoryCache(double repeat_s = 5.0, std::size_t max_tags = 1024);

  /// Remembers memory that came with reads of @p cycle, and attaches remembered memory where
  /// it is due. @p now_s [s] on any monotonic clock.
  void apply(RfidCycle& cycle, double now_s);
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry
  {
    std::vector<std::uint8_t> memory;
    double attached_s;
  };
  double repeat_s_;
  std::size_t max_tags_;
  std::map<std::string, Entry> entries_;
};

}  // namespace rfid_stereo_nav::core
