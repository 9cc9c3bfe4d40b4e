#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>

#include <teleop/app/runtime/teleop_tick.hpp>

namespace teleop::app {

namespace {

// A fault whose condition began this tick.
FaultRecord fault_now(core::Fault kind, std::uint64_t tick, double time_s,
                      hw::HwResult result = hw::HwResult::kOk) noexcept {
  FaultRecord f;
  f.kind = kind;
  f.tick = f.since_tick = tick;
  f.time_s = f.since_s = time_s;
  f.detail = static_cast<std::uint8_t>(result);
  return f;
}

}  // namespace

void TeleopTick::read_master() noexcept {
  if (master_ != nullptr) {
    master_->read(input_.time_s, master_sample_);
  } else {
    master_sample_ = core::MasterSample{};
    master_sample_.stamp_s = input_.time_s;
    master_sample_.valid = true;
  }
  // The operator's enable is AND-ed with the master's (when it counts), the operator's clutch
  // OR-ed with the master's; mixed into a copy, so that a source that leaves its sample
  // untouched between updates never keeps either.
  input_.master = master_sample_;
  const bool master_enabled = !options_.require_master_enable || master_sample_.enabled;
  input_.master.enabled = master_enabled && operator_enabled_;
  input_.master.clutch = input_.master.clutch || operator_clutch_;
}

// One status for every reader: what this tick ended in, and the last request's answer.
void TeleopTick::publish_status(std::uint64_t tick) noexcept {
  published_.ticks_done = tick + 1;
  published_.state = machine_.state();
  published_.reduced_speed = controller_.reduced_speed();
  published_.devices_released = released_;
  published_.fault_count = fault_count_;
  if (fault_count_ > 0)
    published_.last_fault = faults_[std::min(fault_count_, kMaxFaultRecords) - 1];
  status_.publish(published_);
}

TeleopTick::TeleopTick(core::Controller& controller, Hardware& hardware, io::TelemetryLog* log,
                       const TickOptions& options, const std::atomic<int>* stop_requests)
    : controller_(controller),
      hardware_(hardware),
      log_(log),
      options_(options),
      stop_requests_(stop_requests),
      autostart_pending_(options.autostart) {}

void TeleopTick::latch(const FaultRecord& fault) noexcept {
  autostart_pending_ = false;  // after a fault only an explicit start moves the arm again
  if (!machine_.handle(Event::kFault)) return;  // already latched (or stopping)
  fault_standing_ = true;
  if (fault_count_ < kMaxFaultRecords) faults_[fault_count_] = fault;
  ++fault_count_;
}

void TeleopTick::count(hw::HwResult result, ErrorCounter& counter, core::Fault kind,
                       std::uint64_t tick, double time_s) noexcept {
  if (result == hw::HwResult::kOk) {
    counter.consecutive = 0;
    return;
  }
  ++counter.total;
  if (counter.consecutive++ == 0) {
    counter.since_tick = tick;
    counter.since_s = time_s;
  }
  if (counter.consecutive >= options_.max_consecutive_hw_errors) {
    FaultRecord f = fault_now(kind, tick, time_s, result);
    f.since_tick = counter.since_tick;
    f.since_s = counter.since_s;
    f.count = static_cast<std::uint32_t>(counter.consecutive);
    if (kind == core::Fault::kMotorRead) name_failed_motor(f);
    latch(f);
  }
}

void TeleopTick::name_failed_motor(FaultRecord& f) const noexcept {
  // bits: the joints whose reply failed in the newest bus cycle (0: every motor answered, the
  // bus fell behind). The first of them is named unless all failed (the chain as a whole).
  for (std::size_t j = kJointCount; j-- > 0;) {
    if (motor_state_.reply[j] == hw::HwResult::kOk) continue;
    f.bits |= 1U << j;
    f.joint = static_cast<std::int8_t>(j);
  }
  if (f.bits == (1U << kJointCount) - 1) f.joint = -1;
  if (f.joint >= 0) f.motor_id = hardware_.motors->motor_id(static_cast<std::size_t>(f.joint));
}

void TeleopTick::name_alarmed_motor(FaultRecord& f) const noexcept {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (motor_state_.hardware_error[j] == 0) continue;
    f.joint = static_cast<std::int8_t>(j);
    f.motor_id = hardware_.motors->motor_id(j);
    f.bits = motor_state_.hardware_error[j];
    return;
  }
}

void TeleopTick::count_read(hw::HwResult result, ErrorCounter& counter, core::Fault kind,
                            core::Fault device_fault, std::uint64_t tick, double time_s) noexcept {
  if (result != hw::HwResult::kDeviceError) {
    count(result, counter, kind, tick, time_s);
    return;
  }
  // The device answered and reports a fault of its own: a reading, so the read streak ends.
  // A motor's alert has shut it down (torque off until a reboot), an F/T record's fault status
  // makes its data untrustworthy: nothing to wait for, it latches at once.
  counter.consecutive = 0;
  FaultRecord f = fault_now(device_fault, tick, time_s, result);
  if (device_fault == core::Fault::kMotorAlert) {
    name_alarmed_motor(f);
  } else if (device_fault == core::Fault::kMotorTorqueOff) {
    name_limp_motor(f);
  } else {
    f.bits = ft_reading_.status;
  }
  latch(f);
}

void TeleopTick::name_limp_motor(FaultRecord& f) const noexcept {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if ((motor_state_.torque_off & (1U << j)) == 0) continue;
    f.joint = static_cast<std::int8_t>(j);
    f.motor_id = hardware_.motors->motor_id(j);
    return;
  }
}

// Only a start or home from ready begins a homing move; elsewhere the state machine decides.
core::MoveCheck TeleopTick::homing_check() const noexcept {
  if (machine_.state() != State::kReady) return {};
  return controller_.check_home(measured_);
}

// Lifted only while nothing moves: a move under way keeps the speed it began at.
bool TeleopTick::reduced_speed_allowed(bool on) noexcept {
  const State s = machine_.state();
  const bool moving = s == State::kHoming || s == State::kJogging || s == State::kFollowing;
  const bool accepted = on || !moving;
  if (accepted) controller_.set_reduced_speed(on);
  return accepted;
}

bool TeleopTick::carry_out(const TickRequest& request, core::MoveCheck& refusal) noexcept {
  using Kind = TickRequest::Kind;
  switch (request.kind) {
    case Kind::kStart:
      refusal = homing_check();
      if (refusal.refusal != core::MoveRefusal::kNone || !machine_.handle(Event::kStart)) {
        return false;
      }
      autostart_pending_ = false;
      return true;
    case Kind::kHome:
      refusal = homing_check();
      return refusal.refusal == core::MoveRefusal::kNone && machine_.handle(Event::kHome);
    case Kind::kJog:
      jog_joint_taken_ = request.joint;
      jog_delta_taken_rad_ = request.delta_rad;
      if (machine_.state() == State::kReady) {
        refusal = controller_.check_jog(measured_, jog_joint_taken_, jog_delta_taken_rad_);
      }
      return refusal.refusal == core::MoveRefusal::kNone && machine_.handle(Event::kJog);
    case Kind::kHold:
      return machine_.handle(Event::kHold);
    case Kind::kClearFault:
      if (!machine_.handle(Event::kClearFault)) return false;
      fault_standing_ = false;
      return true;
    case Kind::kReducedSpeed:
      return reduced_speed_allowed(request.on);
    case Kind::kOperatorEnable:
      operator_enabled_ = request.on;
      return true;
    case Kind::kOperatorClutch:
      operator_clutch_ = request.on;
      return true;
  }
  return false;
}

// The autostart: the first start without a command, once from ready, unless a start came first.
void TeleopTick::autostart() noexcept {
  if (!autostart_pending_ || machine_.state() != State::kReady) return;
  autostart_pending_ = false;
  autostart_refusal_ = controller_.check_home(measured_);
  if (autostart_refusal_.refusal == core::MoveRefusal::kNone) (void)machine_.handle(Event::kStart);
}

// In the order posted. A move starts from a measurement of this tick: a start, home or jog (and
// whatever was posted after it) waits for a good read.
void TeleopTick::handle_requests(bool measured) noexcept {
  const bool stop =
      requests_.stop_requested() || (stop_requests_ != nullptr && stop_requests_->load() > 0);
  if (stop) machine_.handle(Event::kStop);
  bool start_taken = false;
  for (std::size_t n = 0; n < TickRequests::kCapacity; ++n) {  // bounded: a tick never spins
    const TickRequest* front = requests_.front();
    if (front == nullptr || (front->needs_measurement() && !measured)) break;
    const TickRequest request = *front;
    if (!requests_.take()) continue;  // withdrawn meanwhile: its poster has answered already
    RequestAnswer& answer = published_.answer;
    answer.sequence = request.sequence;
    answer.refusal = {};
    answer.accepted = carry_out(request, answer.refusal);
    start_taken = start_taken || request.kind == TickRequest::Kind::kStart;
  }
  if (measured && !start_taken) autostart();
}

void TeleopTick::enter_state_mode(double time_s) noexcept {
  const State s = machine_.state();
  if (s == mode_state_ && controller_.has_goal()) return;
  if (!has_measurement_) return;  // nothing to hold yet: the controller sends nothing
  bool entered = false;
  switch (s) {
    case State::kHoming:
      entered = controller_.home(measured_);
      break;
    case State::kJogging:
      entered = controller_.jog(measured_, jog_joint_taken_, jog_delta_taken_rad_);
      break;
    case State::kFollowing:
      entered = controller_.follow();
      following_since_s_ = time_s;
      break;
    case State::kInit:
    case State::kReady:
    case State::kFault:
    case State::kStopping:
      entered = controller_.hold(measured_);
      break;
  }
  if (!entered && (s == State::kHoming || s == State::kJogging) && machine_.handle(Event::kHold)) {
    // The move was checked when its request was taken, from this same measurement; should its
    // plan still fail, the arm holds in ready rather than wait in a move that never comes.
    if (controller_.hold(measured_)) mode_state_ = State::kReady;
    return;
  }
  if (entered) mode_state_ = s;
}

void TeleopTick::follow_release_request() noexcept {
  const bool release = requests_.devices_release_requested();
  if (release == released_) return;
  released_ = release;
  if (!release) {
    // What the motors did meanwhile is unknown, and a re-activated motor's goal is its present
    // position: nothing is sent until a good reading, which is then held as a first goal.
    controller_.forget_goal();
    has_measurement_ = false;
  }
  // Published at the end of this tick, which calls no device: every device call of the earlier
  // ticks happens before a reader sees devices_released (the status's publish orders it).
}

void TeleopTick::react(core::ControllerStatus status, std::uint64_t tick, double time_s) noexcept {
  const State s = machine_.state();
  if (s != State::kReady && s != State::kHoming && s != State::kJogging && s != State::kFollowing) {
    return;
  }
  if (const std::optional<core::Fault> fault = status.fault()) {
    FaultRecord f = fault_now(*fault, tick, time_s);
    if (*fault == core::Fault::kIkFailed) f.detail = static_cast<std::uint8_t>(output_.ik_status);
    if (*fault == core::Fault::kForceLimit) {
      f.force_N = output_.unfiltered_force_N.norm();
      f.force_limit_N = controller_.params().safety.force_limit_N;
    }
    latch(f);
  } else if ((status == core::Progress::kHomed && s == State::kHoming) ||
             (status == core::Progress::kJogged && s == State::kJogging)) {
    // Following (or ready) takes over next tick, from this tick's goal: the home pose, or ready
    // holds where the jog arrived.
    machine_.handle(Event::kArrived);
  }
}

TickAction TeleopTick::on_tick(std::uint64_t tick, double time_s) noexcept {
  const auto started = std::chrono::steady_clock::now();

  follow_release_request();
  hw::HwResult motor_read = hw::HwResult::kNotActive;
  hw::HwResult ft_read = hw::HwResult::kNotActive;
  if (!released_) {  // released: not read, and not counted as failed either
    motor_read = hardware_.motors->read(motor_state_);
    // A device error from the motors: an alert (its bits read), else a motor found limp.
    const bool alarmed =
        std::any_of(motor_state_.hardware_error.begin(), motor_state_.hardware_error.end(),
                    [](std::uint8_t e) { return e != 0; });
    const core::Fault device_fault = alarmed || motor_state_.torque_off == 0
                                         ? core::Fault::kMotorAlert
                                         : core::Fault::kMotorTorqueOff;
    count_read(motor_read, motor_read_, core::Fault::kMotorRead, device_fault, tick, time_s);
    ft_read = hardware_.ft->read(ft_reading_);
    count_read(ft_read, ft_read_, core::Fault::kFtRead, core::Fault::kFtStatus, tick, time_s);
  }
  // Only a good, finite reading is a measurement to hold or to move from; a non-finite one
  // still reaches the controller, which refuses it (invalid_input).
  const bool read_ok = motor_read == hw::HwResult::kOk;
  const bool measured = read_ok && motor_state_.position_rad.allFinite();
  if (measured) {
    measured_ = motor_state_.position_rad;
    has_measurement_ = true;
  }

  // Live gains take effect at this tick boundary, before this tick's goal is computed.
  if (requests_.take_gains(pending_gains_)) {
    controller_.retune(pending_gains_);
    // The source's jump check is the mapping's step limit at its scales: it takes them too.
    if (master_ != nullptr) {
      master_->rescale(pending_gains_.scale_position, pending_gains_.scale_rotation);
    }
    published_.gains_applied = pending_gains_.sequence;
  }
  handle_requests(measured);
  enter_state_mode(time_s);

  input_.time_s = time_s - following_since_s_;
  input_.motor_position_rad = read_ok ? motor_state_.position_rad : measured_;
  input_.sensor_W = ft_reading_.sensor_W;
  input_.wrench_fresh = ft_read == hw::HwResult::kOk && ft_reading_.fresh;
  // The adaptive law's feedback; a failed read leaves the joints on their references this tick
  // (the log's adaptive_active shows it).
  input_.output_valid = !released_ && hardware_.output_encoder != nullptr &&
                        hardware_.output_encoder->read(encoder_reading_) == hw::HwResult::kOk;
  input_.output_position_rad = encoder_reading_.joint_position_rad;
  read_master();
  const core::ControllerStatus status = controller_.update(input_, output_);
  react(status, tick, time_s);

  // The controller's output is a complete command: outside following and homing (and on any
  // refused step) it is the held goal. Before the first good read there is none to send (nor
  // after a release, until the next good read); while released nothing is written.
  if (status != core::Progress::kNoGoal && !released_) {
    command_.goal_position_rad = output_.motor_goal_rad;
    command_.profile_velocity_rad_s = output_.profile_velocity_rad_s;
    command_.profile_acceleration_rad_s2 = output_.profile_acceleration_rad_s2;
    count(hardware_.motors->write(command_), motor_write_, core::Fault::kMotorWrite, tick, time_s);
  }

  for (hw::SimulatedDevice* device : hardware_.simulated) device->step(options_.period_s);

  // Each tap is asked once; the sample is filled once for all that are due (bit i: taps_[i]).
  unsigned taps_due = 0;
  for (std::size_t i = 0; i < tap_count_; ++i) {
    if (taps_[i]->due(tick)) taps_due |= 1U << i;
  }
  if (log_ != nullptr || taps_due != 0) {
    fill_sample(tick, time_s);
    sample_.compute_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started)
            .count();
    const io::TickHealth h = health();
    if (log_ != nullptr) log_->push(sample_, h);  // drops, counts in real time; waits under --fast
    for (std::size_t i = 0; i < tap_count_; ++i) {
      if ((taps_due & (1U << i)) != 0) taps_[i]->offer(sample_, h);  // never waits
    }
  }

  publish_status(tick);
  if (machine_.state() == State::kStopping) return TickAction::kStop;
  if (machine_.state() == State::kFault && options_.stop_on_fault) return TickAction::kStop;
  return TickAction::kContinue;
}

io::TickHealth TeleopTick::health() const noexcept {
  io::TickHealth h;
  h.fault_count = static_cast<std::uint32_t>(fault_count_);
  if (fault_count_ > 0) {
    h.last_fault = faults_[std::min(fault_count_, kMaxFaultRecords) - 1].kind;
  }
  h.motor_read_errors = motor_read_.total;
  h.motor_write_errors = motor_write_.total;
  h.ft_read_errors = ft_read_.total;
  h.master_age_s = input_.master.valid ? input_.time_s - input_.master.stamp_s
                                       : std::numeric_limits<double>::infinity();
  return h;
}

void TeleopTick::fill_sample(std::uint64_t tick, double time_s) noexcept {
  sample_.tick = tick;
  sample_.time_s = time_s;
  sample_.state = static_cast<std::uint8_t>(machine_.state());
  sample_.controller_status = output_.status.code();
  sample_.ik_status = static_cast<std::uint8_t>(output_.ik_status);
  sample_.reference_m = output_.reference_m;
  sample_.q_target_rad = output_.q_target_rad;
  sample_.q_reference_rad = output_.q_reference_rad;
  sample_.q_output_rad = input_.output_position_rad;
  sample_.adaptive_chi = output_.adaptive_chi;
  sample_.adaptive_disturbance_rad = output_.adaptive_disturbance_rad;
  sample_.adaptive_active = output_.adaptive_active;
  sample_.motor_goal_rad = output_.motor_goal_rad;
  sample_.motor_position_rad = motor_state_.position_rad;
  sample_.q_measured_rad = controller_.transmission().joint_from_motor(motor_state_.position_rad);
  sample_.sensor_wrench.head<3>() = ft_reading_.sensor_W.force_N;
  sample_.sensor_wrench.tail<3>() = ft_reading_.sensor_W.torque_Nm;
  sample_.base_p_tool_target_m = output_.base_T_tool_target.translation();
  sample_.master_p_m = output_.base_T_master.translation();
  const Eigen::AngleAxisd master_r(output_.base_T_master.linear());
  sample_.master_r_rad = master_r.angle() * master_r.axis();
  sample_.compensation_m = output_.compensation_m;
  sample_.impedance = output_.impedance;
  sample_.base_p_tool_actuated_m = output_.base_T_tool_actuated.translation();
  sample_.tool_wrench.head<3>() = output_.tool_W.force_N;
  sample_.tool_wrench.tail<3>() = output_.tool_W.torque_Nm;
  for (std::size_t i = 0; i < 3; ++i) sample_.compensation_case[i] = output_.compensation_case[i];
  sample_.boosting = output_.boosting;
  sample_.mapping_flags = output_.mapping_flags;
  sample_.reduced_speed = output_.reduced_speed;
  sample_.wrench_status = static_cast<std::uint8_t>(output_.wrench_status);
  sample_.profile_velocity_rad_s = output_.profile_velocity_rad_s;
  sample_.profile_acceleration_rad_s2 = output_.profile_acceleration_rad_s2;
  // A simulated plant's ground truth, for scoring only (stays NaN on real hardware).
  if (hardware_.plant_truth != nullptr) {
    sample_.q_true_rad = hardware_.plant_truth->q_rad;
    sample_.base_p_tool_true_m = hardware_.plant_truth->base_p_tool_m;
    sample_.base_p_plunger_true_m = hardware_.plant_truth->base_p_plunger_m;
    sample_.environment_force_N = hardware_.plant_truth->environment_force_N;
  }
}

}  // namespace teleop::app
