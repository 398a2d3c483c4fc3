// Retry timing for reconnecting to a device: wait, doubling after each failure, bounded.
#pragma once

namespace rfid_stereo_nav::core
{

class Backoff
{
 public:
  /// Waits start at @p initial_s and double up to @p max_s [s].
  Backoff(double initial_s, double max_s) : initial_s_(initial_s), max_s_(max_s) {}

  /// Whether an attempt may be made at @p now_s [s].
  bool due(double now_s) const { return now_s >= next_s_; }
  /// An attempt failed at @p now_s: the next one waits longer.
  void failed(double now_s)
  {
    wait_s_ = wait_s_ > 0.0 ? (2.0 * wait_s_ < max_s_ ? 2.0 * wait_s_ : max_s_) : initial_s_;
    next_s_ = now_s + wait_s_;
  }
  /// An attempt succeeded: the next failure starts from the initial wait again.
  void succeeded() { wait_s_ = 0.0; }
  /// The current wait [s] (0 after a success).
  double wait_s() const { return wait_s_; }

 private:
  double initial_s_, max_s_;
  double wait_s_ = 0.0;
  double next_s_ = 0.0;
};

}  // namespace rfid_stereo_nav::core
