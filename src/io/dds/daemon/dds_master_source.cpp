#include <chrono>

#include <teleop/io/dds/dds_master_source.hpp>

#include "dds_entities.hpp"
#include "geometry_msgs.h"
#include "master_message.hpp"
#include "sensor_msgs.h"

namespace teleop::io::dds {
namespace {

constexpr dds_duration_t kStopPoll = DDS_MSECS(100);  // how soon a stop is seen at the latest

double steady_s() noexcept {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

struct DdsMasterSource::Readers {
  explicit Readers(dds_entity_t participant) : wake(participant) {}
  detail::Entity pose;
  detail::Entity buttons;
  detail::WakeSet wake;
};

DdsMasterSource::DdsMasterSource(Participant& participant, const core::MasterCheckParams& check)
    : check_(check), readers_(std::make_unique<Readers>(participant.handle())) {
  const dds_entity_t p = participant.handle();
  // A best effort pose reader matches a publisher of either reliability (a ROS sensor-data or
  // default one), and only the newest pose matters. The buttons are read reliably: a lost clutch
  // or enable edge would not come again, and only a reliable reader acknowledges, so that a
  // master station can wait until its buttons have arrived before it sends a pose.
  readers_->pose = detail::make_reader(p, &geometry_msgs_msg_dds__PoseStamped__desc,
                                       detail::kMasterPoseTopic, detail::TopicQos::kMasterInput);
  readers_->buttons = detail::make_reader(p, &sensor_msgs_msg_dds__Joy__desc,
                                          detail::kMasterButtonsTopic, detail::TopicQos::kReliable);
  readers_->wake.attach(readers_->pose);
  readers_->wake.attach(readers_->buttons);
  thread_ = std::thread([this] { receive_main(); });
}

DdsMasterSource::DdsMasterSource(const DdsOptions& options, const core::MasterCheckParams& check)
    : DdsMasterSource(std::make_unique<Participant>(options), check) {}

DdsMasterSource::DdsMasterSource(std::unique_ptr<Participant> own,
                                 const core::MasterCheckParams& check)
    : DdsMasterSource(*own, check) {
  own_participant_ = std::move(own);
}

DdsMasterSource::~DdsMasterSource() {
  stop_.store(true, std::memory_order_release);
  readers_->wake.wake();
  if (thread_.joinable()) thread_.join();
}

void DdsMasterSource::receive_main() noexcept {
  while (!stop_.load(std::memory_order_acquire)) {
    readers_->wake.wait(kStopPoll);
    core::MasterCheckScales scales;
    if (scales_.read(scales)) check_.rescale(scales);
    // Buttons first: a pose taken in the same wake carries the newest buttons.
    const bool buttons_changed = take_buttons();
    if (!take_poses() && buttons_changed && latest_.sample.valid) mailbox_.publish(latest_);
    publish_counts();
  }
}

bool DdsMasterSource::take_poses() noexcept {
  bool accepted_any = false;
  const bool ok = detail::take_each<geometry_msgs_msg_dds__PoseStamped_>(
      readers_->pose, [&](const geometry_msgs_msg_dds__PoseStamped_& msg) {
        const core::RawMasterSample raw =
            detail::raw_master_pose(msg.header.stamp.sec, msg.header.stamp.nanosec,
                                    {msg.pose.position.x, msg.pose.position.y, msg.pose.position.z},
                                    {msg.pose.orientation.x, msg.pose.orientation.y,
                                     msg.pose.orientation.z, msg.pose.orientation.w},
                                    latest_.sample);
        core::MasterSample accepted = latest_.sample;
        if (check_.update(raw, detail::wall_time_s(), accepted) != core::MasterReject::kNone) {
          return;
        }
        latest_.sample = accepted;
        latest_.receive_steady_s = steady_s();
        ++latest_.pose_count;
        mailbox_.publish(latest_);
        accepted_any = true;
      });
  if (!ok) ++malformed_;
  return accepted_any;
}

bool DdsMasterSource::take_buttons() noexcept {
  bool changed = false;
  const bool ok = detail::take_each<sensor_msgs_msg_dds__Joy_>(
      readers_->buttons, [&](const sensor_msgs_msg_dds__Joy_& msg) {
        std::uint32_t bits = 0;
        if (!detail::joy_button_bits({msg.buttons._buffer, msg.buttons._length}, bits)) {
          ++malformed_;  // no clutch state to take, or more buttons than bits: refused, counted
          return;
        }
        latest_.sample.clutch = (bits & core::kMasterButtonClutch) != 0;
        latest_.sample.enabled = (bits & core::kMasterButtonEnable) != 0;
        latest_.sample.buttons = bits;
        ++buttons_taken_;
        changed = true;
      });
  if (!ok) ++malformed_;
  return changed;
}

void DdsMasterSource::publish_counts() noexcept {
  const core::MasterCheckCounts& c = check_.counts();
  accepted_.store(c.accepted, std::memory_order_relaxed);
  for (std::size_t i = 0; i < rejected_.size(); ++i) {
    rejected_[i].store(c.rejected[i], std::memory_order_relaxed);
  }
  buttons_.store(buttons_taken_, std::memory_order_relaxed);
  dds_sample_lost_status_t lost{};  // gaps the best-effort transport saw (cumulative)
  if (dds_get_sample_lost_status(readers_->pose.get(), &lost) == DDS_RETCODE_OK) {
    lost_.store(lost.total_count, std::memory_order_relaxed);
  }
  malformed_count_.store(malformed_, std::memory_order_relaxed);
}

void DdsMasterSource::read(double time_s, core::MasterSample& sample) noexcept {
  (void)mailbox_.read(taken_);
  if (!taken_.sample.valid) {  // nothing accepted yet: the watchdog holds
    sample = core::MasterSample{};
    return;
  }
  sample = taken_.sample;
  // Stamped on the loop's clock by its true age, so a silent master ages in every state.
  const double age_s = std::max(0.0, steady_s() - taken_.receive_steady_s);
  sample.stamp_s = time_s - age_s;
}

void DdsMasterSource::rescale(double scale_position, double scale_rotation) noexcept {
  scales_.publish({scale_position, scale_rotation});
}

MasterInputCounts DdsMasterSource::counts() const noexcept {
  MasterInputCounts c;
  c.accepted = accepted_.load(std::memory_order_relaxed);
  for (std::size_t i = 0; i < rejected_.size(); ++i) {
    c.rejected[i] = rejected_[i].load(std::memory_order_relaxed);
  }
  c.buttons = buttons_.load(std::memory_order_relaxed);
  c.malformed = malformed_count_.load(std::memory_order_relaxed);
  c.lost = lost_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace teleop::io::dds
