#include "rfid_stereo_nav/core/drivers/tag_memory_cache.h"

#include <algorithm>
#include <set>

namespace rfid_stereo_nav::core
{

TagMemoryCache::TagMemoryCache(double repeat_s, std::size_t max_tags)
    : repeat_s_(repeat_s), max_tags_(max_tags)
{}

void TagMemoryCache::apply(RfidCycle& cycle, double now_s)
{
  std::set<std::string> handled;
  for (RfidTagRead& r : cycle.reads) {
    if (!handled.insert(r.tag_id).second) continue;  // only a tag's first read in the cycle
    if (!r.memory.empty()) {
      entries_[r.tag_id] = Entry{r.memory, now_s};
      continue;
    }
    const auto it = entries_.find(r.tag_id);
    if (it == entries_.end() || now_s - it->second.attached_s < repeat_s_) continue;
    r.memory = it->second.memory;
    it->second.attached_s = now_s;
  }
  while (entries_.size() > max_tags_) {
    const auto oldest = std::min_element(
        entries_.begin(), entries_.end(),
        [](const auto& a, const auto& b) { return a.second.attached_s < b.second.attached_s; });
    entries_.erase(oldest);
  }
}

}  // namespace rfid_stereo_nav::core
