// The paper's detection buffer: the last N inventory results of one tag (1 = seen).
#pragma once

#include <cstdint>
#include <vector>

namespace rfid_stereo_nav::core
{

/**
 * Ring buffer of the last capacity() cycle results of one tag. The paper keeps N = 10 and
 * reads "9 of the last 10 seen" as a detection probability of 0.9; it is used for the
 * calibration of the table model and for a tag's detection rate and lost state.
 */
class DetectionBuffer
{
 public:
  /// @p capacity > 0 cycles (paper: 10).
  explicit DetectionBuffer(std::size_t capacity = 10);

  void push(bool seen);
  /// Fraction of the stored cycles in which the tag was seen; 0 when empty.
  double fraction() const;
  /// Number of stored cycles (<= capacity()).
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return bits_.size(); }
  bool full() const { return size_ == bits_.size(); }
  /// Whether the tag was seen in any stored cycle.
  bool anySeen() const { return seen_count_ > 0; }
  void clear();

 private:
  std::vector<std::uint8_t> bits_;
  std::size_t next_ = 0;
  std::size_t size_ = 0;
  std::size_t seen_count_ = 0;
};

}  // namespace rfid_stereo_nav::core
