#pragma once
// compensation.axes.<x|y|z>: one axis of Eq. 8, compensated or not, with its own coefficient table
// as columns of as many rows as a fit gives (1 … core::kMaxCompensationRows), and the checks
// across keys that per-key validation cannot see (equal column lengths, increasing amplitudes,
// a reversal boost that can act).

#include <array>
#include <cstddef>

#include <teleop/app/config/config_visitor.hpp>
#include <teleop/core/compensation_table.hpp>
#include <teleop/core/static_compensation.hpp>

namespace teleop::app {

struct LoadedConfig;

/// A coefficient table as the YAML holds it: one list per column, each with its own length until
/// check_compensation() has made sure they are equal.
struct CompensationColumns {
  std::array<double, core::kMaxCompensationRows> amplitude_m{};       ///< row amplitudes [m]
  std::size_t amplitude_rows{0};                                      ///< entries in amplitude_m
  std::array<std::array<double, core::kMaxCompensationRows>, 4> k{};  ///< k1..k4, per row
  std::array<std::size_t, 4> k_rows{};                                ///< entries in each k_i
};

/// One base_link axis of Eq. 8.
struct CompensatedAxisConfig {
  bool enabled{false};        ///< X_c along the axis (else zero)
  int sign{1};                ///< +1 or −1: X_s ≥ 0 (into the contact) along +axis or −axis
  CompensationColumns table;  ///< k1..k4 by amplitude
};

/// The config's form of a core axis (its direction along base axis i).
[[nodiscard]] CompensatedAxisConfig axis_config_of(const core::CompensatedAxis& axis,
                                                   std::size_t i) noexcept;
/// The core's form of a checked config axis i.
[[nodiscard]] core::CompensatedAxis compensated_axis(const CompensatedAxisConfig& c,
                                                     std::size_t i) noexcept;

/// The axes' defaults: the core's (only Table II's own axis, −z, compensated).
[[nodiscard]] std::array<CompensatedAxisConfig, core::kCompensatedAxes>
default_compensated_axes() noexcept;

/// compensation.axes: x, y and z.
void visit_compensated_axes(ConfigVisitor& v,
                            std::array<CompensatedAxisConfig, core::kCompensatedAxes>& axes);

/// Throws ConfigError naming the key: a table's columns of unequal length or amplitudes not
/// increasing, on any axis; a reversal boost that cannot act in a static mode (the normal profile
/// velocity 0, the motors' highest already).
void check_compensation(const LoadedConfig& loaded);

}  // namespace teleop::app
