#include <teleop/app/config/config.hpp>
#include <teleop/app/config/config_compensation.hpp>

#include <teleop/app/config/text_format.hpp>

namespace teleop::app {
namespace {

constexpr std::array<const char*, core::kCompensatedAxes> kAxisNames{"x", "y", "z"};
constexpr std::array<const char*, 4> kCoefficientNames{"k1", "k2", "k3", "k4"};

void visit_table(ConfigVisitor& t, CompensationColumns& c) {
  t.number_list("amplitude_m", c.amplitude_m, c.amplitude_rows,
                {.unit = "m",
                 .doc = "the rows' amplitudes, increasing (Table II: 5 and 6 mm); as many rows as "
                        "the fit gave, up to 8",
                 .min = 0.0,
                 .min_exclusive = true});
  constexpr std::array<const char*, 4> kDocs{
      "k1 per row (X_s >= 0, rising)", "k2 per row (X_s < 0, falling)",
      "k3 per row (X_s >= 0, falling)", "k4 per row (X_s < 0, rising)"};
  for (std::size_t i = 0; i < 4; ++i) {
    // Above −1: k = −1 commands no motion and below it the arm would move against X_s. The top
    // is wide enough for an undamped fit (tools/fit-compensation) on a run that lost most of its
    // stroke; the step guard and the workspace box still bound what reaches the motors.
    t.number_list(kCoefficientNames[i], c.k[i], c.k_rows[i],
                  {.doc = kDocs[i], .min = -1.0, .max = 100.0, .min_exclusive = true});
  }
}

std::string table_key(std::size_t axis, const char* column) {
  return std::string("compensation.axes.") + kAxisNames[axis] + ".table." + column;
}

}  // namespace

CompensatedAxisConfig axis_config_of(const core::CompensatedAxis& axis, std::size_t i) noexcept {
  CompensatedAxisConfig c;
  c.enabled = axis.enabled;
  c.sign = axis.direction[static_cast<Eigen::Index>(i)] < 0.0 ? -1 : 1;
  c.table.amplitude_rows = axis.table.row_count;
  for (std::size_t r = 0; r < axis.table.row_count; ++r) {
    c.table.amplitude_m[r] = axis.table.rows[r].amplitude_m;
    for (std::size_t j = 0; j < 4; ++j) c.table.k[j][r] = axis.table.rows[r].k[j];
  }
  c.table.k_rows.fill(axis.table.row_count);
  return c;
}

core::CompensatedAxis compensated_axis(const CompensatedAxisConfig& c, std::size_t i) noexcept {
  core::CompensatedAxis axis;
  axis.enabled = c.enabled;
  axis.direction =
      static_cast<double>(c.sign) * Eigen::Vector3d::Unit(static_cast<Eigen::Index>(i));
  axis.table.row_count = c.table.amplitude_rows;
  for (std::size_t r = 0; r < c.table.amplitude_rows; ++r) {
    axis.table.rows[r].amplitude_m = c.table.amplitude_m[r];
    for (std::size_t j = 0; j < 4; ++j) axis.table.rows[r].k[j] = c.table.k[j][r];
  }
  return axis;
}

std::array<CompensatedAxisConfig, core::kCompensatedAxes> default_compensated_axes() noexcept {
  const core::StaticCompensationParams defaults;
  std::array<CompensatedAxisConfig, core::kCompensatedAxes> axes;
  for (std::size_t i = 0; i < axes.size(); ++i) axes[i] = axis_config_of(defaults.axes[i], i);
  return axes;
}

void visit_compensated_axes(ConfigVisitor& v,
                            std::array<CompensatedAxisConfig, core::kCompensatedAxes>& axes) {
  for (std::size_t i = 0; i < axes.size(); ++i) {
    CompensatedAxisConfig& a = axes[i];
    v.section(kAxisNames[i], [&](ConfigVisitor& s) {
      s.boolean("enabled", a.enabled,
                {.doc = "Eq. 8 along this base_link axis (default: z only, the axis Table II was "
                        "fitted on; off, X_c is zero along it)"});
      integer(s, "sign", a.sign,
              {.doc = "+1 or -1: the direction of X_s >= 0 (into the contact) along the axis",
               .min = -1,
               .max = 1,
               .nonzero = true});
      s.section("table", [&](ConfigVisitor& t) { visit_table(t, a.table); });
    });
  }
}

void check_compensation(const LoadedConfig& loaded) {
  const Config& c = loaded.config;
  for (std::size_t i = 0; i < core::kCompensatedAxes; ++i) {
    const CompensationColumns& t = c.compensation.axes[i].table;
    for (std::size_t j = 0; j < 4; ++j) {
      if (t.k_rows[j] != t.amplitude_rows) {
        throw loaded.origins.error(
            table_key(i, kCoefficientNames[j]),
            "needs one value per row of amplitude_m (" + std::to_string(t.amplitude_rows) + ")",
            std::to_string(t.k_rows[j]) + " values");
      }
    }
    for (std::size_t r = 1; r < t.amplitude_rows; ++r) {
      if (!(t.amplitude_m[r] > t.amplitude_m[r - 1])) {
        throw loaded.origins.error(table_key(i, "amplitude_m"),
                                   "rows must have increasing amplitudes",
                                   detail::shortest(t.amplitude_m[r]));
      }
    }
  }
  const core::ReversalBoostParams& boost = c.compensation.reversal;
  if (core::runs_static(c.compensation.mode) && boost.enabled &&
      !core::boost_can_act({.profile_velocity_rad_s = c.controller.profile_velocity_rad_s})) {
    throw loaded.origins.error(
        "compensation.reversal_boost.enabled",
        "the boost cannot act: controller.profile_velocity_rad_s is 0, the motors' highest "
        "already; give the motors a finite normal profile, or set enabled: false",
        "true");
  }
  if (core::runs_static(c.compensation.mode) && boost.enabled &&
      c.controller.profile_acceleration_rad_s2 > 0.0) {
    // The boost ends with the motor still near its highest speed; a finite acceleration then
    // cannot stop it in time (measured on tracking-5mm-comp with 0.3 rad/s and 1 rad/s^2: the
    // motor overshoots and the run ends in force_limit at 10.6 s).
    throw loaded.origins.error(
        "compensation.reversal_boost.enabled",
        "the boost needs controller.profile_acceleration_rad_s2 0 (the highest): after the boost "
        "a finite acceleration cannot stop the motor in time",
        "true");
  }
}

}  // namespace teleop::app
