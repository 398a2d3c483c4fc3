// rfid_reader: the RFID reader on a serial line -> one RfidInventory per inventory cycle.
//
// Publishes   rfid/inventory   (rfid_stereo_nav/RfidInventory; stamp: end of the cycle)
//             /diagnostics     (link state and every counter of the reader client)
// Parameters  ~config_file (launch/config/rfid_reader.yaml), ~port, ~baud (override the file)
//
// A tag's memory is read once, on first sight, then attached again to its reads every 5 s
// from a cache, so that a tag localizer started later still learns what each tag is.
//
// Cycles run in their own thread on the wall clock; a failed cycle is not published (a
// partial cycle would turn lost reports into false misses) but counted and logged.

#include "rfid_stereo_nav/core/common/backoff.h"
#include "rfid_stereo_nav/core/common/clock.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/drivers/rfid_reader.h"
#include "rfid_stereo_nav/core/drivers/rfid_reader_config.h"
#include "rfid_stereo_nav/core/drivers/serial_port.h"
#include "rfid_stereo_nav/core/drivers/tag_memory_cache.h"
#include "rfid_stereo_nav/ros/inventory_conversions.h"
#include "rfid_stereo_nav/ros/nodelet_startup.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <rfid_stereo_nav/RfidInventory.h>
#include <ros/ros.h>
#include <pluginlib/class_list_macros.hpp>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

namespace rfid_stereo_nav
{

class RfidReaderNodelet : public nodelet::Nodelet
{
 public:
  ~RfidReaderNodelet() override
  {
    running_ = false;
    if (loop_.joinable()) loop_.join();
  }

 private:
  void onInit() override
  {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    const std::string config_file =
        requireStringParam(pnh, getName(), "config_file", "give the path of an rfid_reader.yaml");
    const std::string port =
        requireStringParam(pnh, getName(), "port", "the reader's serial device");
    try {
      config_ = core::loadRfidReaderConfig(config_file);
      pnh.param("baud", config_.baud, config_.baud);
      if (!core::supportedBaud(config_.baud)) {
        throw core::ConfigError("~baud " + std::to_string(config_.baud) + " is not supported");
      }
    } catch (const core::ConfigError& e) {
      failStartup(getName(), e.what());
    }
    port_ = std::make_unique<core::SerialPort>(core::SerialConfig{port, config_.baud});
    backoff_ =
        std::make_unique<core::Backoff>(config_.reconnect_initial_s, config_.reconnect_max_s);
    inventory_pub_ = getNodeHandle().advertise<RfidInventory>("rfid/inventory", 50);
    diagnostics_.setHardwareID("rfid reader (" + port + ", " + config_.reader.codec + ")");
    diagnostics_.add("rfid reader", this, &RfidReaderNodelet::diagnose);
    diagnostics_timer_ = getNodeHandle().createWallTimer(
        ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { diagnostics_.update(); });
    running_ = true;
    loop_ = std::thread([this] { cycleLoop(); });
  }

  void cycleLoop()
  {
    const auto period = std::chrono::duration<double>(1.0 / config_.cycle_rate_hz);
    auto next = std::chrono::steady_clock::now();
    while (running_ && ros::ok()) {
      cycleOnce();
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      const auto now = std::chrono::steady_clock::now();
      if (next < now) next = now;  // a slow cycle delays the next one, never a burst
      std::this_thread::sleep_until(next);
    }
  }

  void cycleOnce()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!reader_) {
      if (!backoff_->due(core::steadyNowSeconds())) return;
      std::string error;
      if (!port_->open(&error)) {
        backoff_->failed(core::steadyNowSeconds());
        problem_ = error;
        NODELET_WARN_THROTTLE(10.0, "rfid reader: %s (retrying)", error.c_str());
        return;
      }
      reader_ = std::make_unique<core::RfidReader>(*port_, config_.reader);
      ++connections_;
    }
    core::RfidInventoryResult r = reader_->runInventory();
    if (r.ok()) {
      consecutive_failures_ = 0;
      backoff_->succeeded();
      memory_cache_.apply(r.cycle, core::steadyNowSeconds());
      inventory_pub_.publish(toMsg(r.cycle, config_.frame_id, ros::Time::now()));
      return;
    }
    problem_ = r.detail;
    NODELET_WARN_THROTTLE(5.0, "rfid reader: cycle failed: %s", r.detail.c_str());
    if (r.failure == core::RfidFailure::kStreamClosed ||
        ++consecutive_failures_ >= config_.max_consecutive_failures) {
      saved_ = reader_->counters();
      reader_.reset();
      port_->close();
      consecutive_failures_ = 0;
      backoff_->failed(core::steadyNowSeconds());
    }
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const core::RfidReaderCounters c = reader_ ? reader_->counters() : saved_;
    if (!reader_) {
      s.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "not connected: " + problem_);
    } else if (c.failed_cycles > last_failed_) {
      s.summary(diagnostic_msgs::DiagnosticStatus::WARN, "cycles failing: " + problem_);
    } else {
      s.summary(diagnostic_msgs::DiagnosticStatus::OK, "cycling");
    }
    last_failed_ = c.failed_cycles;
    s.add("device", port_->config().device);
    s.add("codec", config_.reader.codec);
    s.add("connections", connections_);
    s.add("cycles", c.cycles);
    s.add("failed cycles", c.failed_cycles);
    s.add("timeouts", c.timeouts);
    s.add("incomplete cycles", c.incomplete_cycles);
    s.add("CRC errors", c.crc_errors);
    s.add("resyncs", c.resyncs);
    s.add("discarded bytes", c.discarded_bytes);
    s.add("reader errors", c.reader_errors);
    s.add("memory reads", c.memory_reads);
    s.add("memory failures", c.memory_failures);
    s.add("last problem", problem_);
  }

  core::RfidReaderDriverConfig config_;
  std::unique_ptr<core::SerialPort> port_;
  std::unique_ptr<core::RfidReader> reader_;
  std::unique_ptr<core::Backoff> backoff_;
  core::TagMemoryCache memory_cache_{5.0};
  core::RfidReaderCounters saved_;
  std::uint64_t last_failed_ = 0, connections_ = 0;
  int consecutive_failures_ = 0;
  std::string problem_;
  ros::Publisher inventory_pub_;
  diagnostic_updater::Updater diagnostics_;
  ros::WallTimer diagnostics_timer_;
  std::thread loop_;
  std::atomic<bool> running_{false};
  std::mutex mutex_;
};

}  // namespace rfid_stereo_nav

PLUGINLIB_EXPORT_CLASS(rfid_stereo_nav::RfidReaderNodelet, nodelet::Nodelet)
