#pragma once
// The ATI mini45 behind a Net F/T box, over RDT/UDP. configure() checks the box answers;
// activate() starts real-time streaming; each read() drains the socket without blocking, keeps
// the newest record by the signed difference of rdt_sequence (core::SequenceWindow: duplicates
// and late records dropped, gaps counted as losses, and a record that was counted lost and
// arrives late counted once, as reordered, and dropped: the newer one is already taken), resends
// the start request while nothing comes, and reports a timeout once the box has been silent for
// silence_timeout_s.
//
// The RDT sequence starts again at 1 when the box reboots (and with each new stream): a record
// far behind the last accepted one is then not late but the first of a new count. The driver
// forgets the last sequence whenever it sends a start request (the box answers a new stream),
// and takes up a new count by itself after kRestartRecords records in a row, each newer than
// the one before, that are all behind the last accepted one (a reboot it did not see, or one
// record with a far-ahead sequence). recover() starts streaming again afresh.

#include <cstdint>
#include <string>

#include <teleop/core/sequence_window.hpp>
#include <teleop/hw/ati/net_ft_params.hpp>
#include <teleop/hw/ati/rdt_codec.hpp>
#include <teleop/hw/device_report.hpp>
#include <teleop/hw/force_torque_sensor.hpp>

namespace teleop::hw::ati {

/// Counters, written by read() only (the loop thread); read them once the loop has stopped.
struct NetFtStats {
  std::uint64_t records{0};        ///< records accepted
  std::uint64_t lost{0};           ///< records missing between accepted ones, never received
  std::uint64_t duplicates{0};     ///< records with the last accepted sequence again
  std::uint64_t reordered{0};      ///< records that came after a newer one: dropped, not lost
  std::uint64_t stale{0};          ///< other records older than the last accepted one
  std::uint64_t malformed{0};      ///< datagrams that are not one record
  std::uint64_t resends{0};        ///< start requests resent while silent
  std::uint64_t status_faults{0};  ///< accepted records whose status is a fault
  std::uint64_t restarts{0};       ///< sequence restarts taken up (a box reboot, a new stream)
};

class NetFtSensor final : public ForceTorqueSensor {
 public:
  /// Records in a row behind the last accepted one, in rising order, that are a new count.
  static constexpr int kRestartRecords = 3;
  /// A jump ahead larger than this is a new count too, not lost records (65 s at 1 kHz).
  static constexpr std::int32_t kMaxGap = 1 << 16;

  explicit NetFtSensor(NetFtParams params);
  ~NetFtSensor() override;

  /// Opens the socket and waits for a first record; HardwareError naming the address if none.
  void configure() override;
  void activate() override;
  /// Stops streaming.
  void deactivate() noexcept override;

  /// After a fault (silence, a fault status, a sequence it could not follow): forgets the
  /// sequence, sends a start request and waits up to answer_timeout_s for a record. Off the loop.
  RecoverResult recover() noexcept override;

  HwResult read(FtReading& reading) noexcept override;
  HwResult bias() noexcept override;

  [[nodiscard]] const NetFtStats& stats() const noexcept { return stats_; }
  /// The run summary's "ft" section (after the loop stopped).
  [[nodiscard]] DeviceReport report() const;
  [[nodiscard]] const NetFtParams& params() const noexcept { return params_; }

 private:
  bool send(RdtCommand command) noexcept;
  /// Sends start requests until a record comes or answer_timeout_s passes; true if one came.
  bool await_record() noexcept;
  /// Drains the socket; true when a newer record was taken into record.
  bool drain(RdtRecord& record) noexcept;

  NetFtParams params_;
  int fd_{-1};
  bool active_{false};
  core::SequenceWindow sequence_;  // the RDT sequence: newest taken, lost and reordered
  int behind_run_{0};              // records in a row behind the newest taken, rising
  std::uint32_t behind_last_{0};   // the newest of them
  bool fault_seen_{false};         // read() returned a fault since the last recover()
  double last_record_s_{0.0};
  double last_request_s_{0.0};
  NetFtStats stats_{};
};

}  // namespace teleop::hw::ati
