#include "rfid_stereo_nav/core/rfid/detection_buffer.h"

#include <algorithm>
#include <stdexcept>

namespace rfid_stereo_nav::core
{

DetectionBuffer::DetectionBuffer(std::size_t capacity) : bits_(capacity, 0)
{
  if (capacity == 0) throw std::invalid_argument("DetectionBuffer: capacity must be > 0");
}

void DetectionBuffer::push(bool seen)
{
  if (full()) seen_count_ -= bits_[next_];
  bits_[next_] = seen ? 1 : 0;
  seen_count_ += bits_[next_];
  next_ = (next_ + 1) % bits_.size();
  if (!full()) ++size_;
}

double DetectionBuffer::fraction() const
{
  return size_ == 0 ? 0.0 : static_cast<double>(seen_count_) / static_cast<double>(size_);
}

void DetectionBuffer::clear()
{
  std::fill(bits_.begin(), bits_.end(), 0);
  next_ = size_ = seen_count_ = 0;
}

}  // namespace rfid_stereo_nav::core
