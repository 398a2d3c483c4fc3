#include "rfid_stereo_nav/core/drivers/tag_memory_cache.h"

#include <gtest/gtest.h>

using namespace rfid_stereo_nav::core;

namespace
{

RfidCycle cycleOf(const std::vector<std::pair<std::string, bool>>& reads)
{
  RfidCycle c;
  for (const auto& [id, with_memory] : reads) {
    RfidTagRead r;
    r.tag_id = id;
    if (with_memory) r.memory.assign(72, static_cast<std::uint8_t>(id.size()));
    c.reads.push_back(r);
  }
  return c;
}

}  // namespace

TEST(TagMemoryCache, AttachesRememberedMemoryAgainOnlyWhenDue)
{
  TagMemoryCache cache(5.0);
  RfidCycle first = cycleOf({{"A1", true}});
  cache.apply(first, 0.0);
  RfidCycle soon = cycleOf({{"A1", false}});
  cache.apply(soon, 2.0);
  EXPECT_TRUE(soon.reads[0].memory.empty());
  RfidCycle later = cycleOf({{"A1", false}, {"A1", false}});
  cache.apply(later, 5.5);
  ASSERT_EQ(later.reads[0].memory.size(), 72u);
  EXPECT_TRUE(later.reads[1].memory.empty()) << "once per cycle";
  RfidCycle again = cycleOf({{"A1", false}});
  cache.apply(again, 6.0);
  EXPECT_TRUE(again.reads[0].memory.empty());
}

TEST(TagMemoryCache, UnknownTagsGetNothingAndTheCacheIsBounded)
{
  TagMemoryCache cache(1.0, 2);
  RfidCycle c = cycleOf({{"B1", false}});
  cache.apply(c, 10.0);
  EXPECT_TRUE(c.reads[0].memory.empty());
  RfidCycle many = cycleOf({{"C1", true}, {"C2", true}, {"C3", true}});
  cache.apply(many, 11.0);
  EXPECT_EQ(cache.size(), 2u);
}
