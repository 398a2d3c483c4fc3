// The simulator's frame worker (one frame at a time; the asker waits for a late frame) and its
// periodic outputs.
#include "rfid_stereo_nav/core/sim/frame_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

using namespace rfid_stereo_nav::core;

TEST(PeriodicDue, OncePerPeriodAndNoBurstAfterAStall)
{
  PeriodicDue due{0.1, 0.0};
  int count = 0;
  for (int i = 0; i <= 100; ++i) count += due.at(i * 0.01);  // 0 to 1 s in 10 ms steps
  EXPECT_EQ(count, 11);                                      // at 0, 0.1, ..., 1.0
  // A stall of 0.5 s: one output, then the period again from there.
  EXPECT_TRUE(due.at(1.6));
  EXPECT_FALSE(due.at(1.65));
  EXPECT_TRUE(due.at(1.7));
  PeriodicDue never{0.0, 0.0};
  EXPECT_FALSE(never.at(5.0));
}

TEST(FrameWorker, DrawsEveryJobInOrderAndMakesTheAskerWaitForALateOne)
{
  std::vector<double> drawn;
  std::atomic<bool> slow{true};
  {
    FrameWorker worker([&](const FrameJob& j) {
      if (slow) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      drawn.push_back(j.time_s);
    });
    EXPECT_FALSE(worker.submit(FrameJob{0.0, {}, {}}));
    // The first frame takes 50 ms: the second has to wait for it.
    EXPECT_TRUE(worker.submit(FrameJob{0.1, {}, {}}));
    slow = false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_FALSE(worker.submit(FrameJob{0.2, {}, {}}));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(worker.framesDrawn(), 3u);
    EXPECT_GT(worker.meanDrawMs(), 50.0 / 3.0 * 0.9);
  }
  EXPECT_EQ(drawn, (std::vector<double>{0.0, 0.1, 0.2}));
}
