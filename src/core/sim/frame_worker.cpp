#include "rfid_stereo_nav/core/sim/frame_worker.h"

#include <chrono>

namespace rfid_stereo_nav::core
{

bool PeriodicDue::at(double t_s)
{
  if (period_s <= 0.0 || t_s + 1e-9 < next_s) return false;
  next_s += period_s;
  if (next_s < t_s) next_s = t_s + period_s;
  return true;
}

FrameWorker::FrameWorker(std::function<void(const FrameJob&)> draw)
    : draw_(std::move(draw)), thread_([this] { run(); })
{}

FrameWorker::~FrameWorker()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
  }
  cv_.notify_all();
  thread_.join();
}

bool FrameWorker::submit(const FrameJob& job)
{
  std::unique_lock<std::mutex> lock(mutex_);
  const bool waited = pending_;
  cv_.wait(lock, [this] { return !pending_ || !running_; });
  pending_ = true;
  job_ = job;
  cv_.notify_all();
  return waited;
}

void FrameWorker::run()
{
  for (;;) {
    FrameJob job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return pending_ || !running_; });
      if (!running_) return;
      job = job_;
    }
    const auto start = std::chrono::steady_clock::now();
    draw_(job);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard<std::mutex> lock(mutex_);
    ++drawn_;
    draw_ms_sum_ += ms;
    pending_ = false;
    cv_.notify_all();
  }
}

std::uint64_t FrameWorker::framesDrawn() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return drawn_;
}

double FrameWorker::meanDrawMs() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return drawn_ > 0 ? draw_ms_sum_ / static_cast<double>(drawn_) : 0.0;
}

}  // namespace rfid_stereo_nav::core
