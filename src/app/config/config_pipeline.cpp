#include <teleop/app/config/config_pipeline.hpp>

namespace teleop::app {
namespace {

// A 0/1 list for per-axis switches (the visitor has no list of booleans).
template <std::size_t N>
void switches(ConfigVisitor& v, std::string_view key, std::array<bool, N>& on, const Field& f) {
  std::array<int, N> ints{};
  for (std::size_t i = 0; i < N; ++i) ints[i] = on[i] ? 1 : 0;
  Field g = f;
  g.min = 0;
  g.max = 1;
  integers(v, key, ints, g);
  for (std::size_t i = 0; i < N; ++i) on[i] = ints[i] != 0;
}

void visit_adaptive(ConfigVisitor& v, CompensationConfig& c) {
  core::AdaptiveBacklashParams& a = c.adaptive;
  v.number("k", a.k,
           {.doc = "gain on omega (paper: 15; 2 settles on DYNAMIXELs, checked at start against "
                   "the motors)",
            .min = 0.0});
  v.number(
      "alpha", a.alpha,
      {.unit = "1/s", .doc = "integral weight in omega = e + alpha*int(e) (paper: 5)", .min = 0.0});
  v.number("delta1", a.delta1,
           {.unit = "1/(rad^2*s)", .doc = "adaptation rate of chi (paper: 10)", .min = 0.0});
  v.number("delta2", a.delta2,
           {.unit = "1/s", .doc = "adaptation rate of D (paper: 10)", .min = 0.0});
  v.number("switching_width_rad", a.switching_width_rad,
           {.unit = "rad",
            .doc = "eps of sgn(w) ~ w/(|w| + eps); Dmax/eps adds to k near w = 0 (paper: 0.01)",
            .min = 0.0,
            .min_exclusive = true});
  v.number("chi_initial", a.chi_initial, {.doc = "chi(0), the estimate of 1/c (paper: 1)"});
  v.number("chi_min", a.chi_min,
           {.doc = "projection: lower bound of chi", .min = 0.0, .min_exclusive = true});
  v.number("chi_max", a.chi_max, {.doc = "projection: upper bound of chi", .min = 0.0});
  v.number("disturbance_initial_rad", a.disturbance_initial_rad,
           {.unit = "rad", .doc = "D(0) (paper: 0)", .min = 0.0});
  v.number("disturbance_max_rad", a.disturbance_max_rad,
           {.unit = "rad",
            .doc = "projection: upper bound Dmax of D, about the largest backlash half-width",
            .min = 0.0});
  switches(v, "joints", c.adaptive_joints,
           {.doc = "per joint 1 … 6, 1 = the law runs on it (adaptive, both)"});
}

}  // namespace

void visit_master(ConfigVisitor& v, MasterConfig& c) {
  choice(v, "source", c.source, kMasterSourceNames,
         {.doc = "X_m: reference (the built-in generator, reference.*), replay (a CSV), udp (a "
                 "haptic-device bridge, master.udp.*) or dds (rt/teleop/master_pose and "
                 "master_buttons, dds.*)"});
  choice(v, "space", c.space, kMasterSpaceNames,
         {.doc = "cartesian (X_m through the mapping and the IK) or joint (the reference's value "
                 "in rad drives master.joint; the others hold)"});
  integer(v, "joint", c.joint,
          {.doc = "space: joint: the driven joint (1 … 6)", .min = 1, .max = kJointCount});
  v.section("replay", [&](ConfigVisitor& s) {
    s.text("path", c.replay_path,
           {.doc = "CSV: time_s,x_m,y_m,z_m,qx,qy,qz,qw,clutch[,buttons]; a relative path is "
                   "taken from the folder of the file that names it",
            .path = true});
  });
  v.boolean("require_enable", c.require_enable,
            {.doc = "the slave follows only while the master's enable (deadman) button is "
                    "pressed: udp bit 1, dds buttons[1], replay buttons bit 1 (the reference has "
                    "none: always enabled); false: the button is not looked at"});
  v.number(
      "max_age_s", c.max_age_s,
      {.unit = "s",
       .doc = "udp, dds: a sample stamped this much older (or further ahead) than its arrival, "
              "on this machine's clock, is refused as stale (future)",
       .min = 0.0,
       .min_exclusive = true});
  v.section("udp", [&](ConfigVisitor& s) {
    s.text("address", c.udp_address, {.doc = "IPv4 address the master socket binds"});
    integer(s, "port", c.udp_port, {.doc = "UDP port of the master datagrams", .min = 1});
  });
}

void visit_mapping(ConfigVisitor& v, core::MappingParams& c) {
  v.number("scale_position", c.scale_position,
           {.doc = "s_p: slave displacement per master displacement",
            .min = 0.0,
            .max = 10.0,
            .live = true});
  v.number(
      "scale_rotation", c.scale_rotation,
      {.doc = "s_r: slave rotation per master rotation", .min = 0.0, .max = 10.0, .live = true});
  Eigen::Vector3d rv =
      Eigen::AngleAxisd(c.registration).angle() * Eigen::AngleAxisd(c.registration).axis();
  numbers(v, "registration", rv,
          {.unit = "rad",
           .doc = "R_reg: the master frame's orientation in base_link, as a rotation vector"});
  const double angle = rv.norm();
  c.registration = angle > 0.0 ? Eigen::AngleAxisd(angle, rv / angle).toRotationMatrix()
                               : Eigen::Matrix3d::Identity();
  v.number(
      "max_translation_step_m", c.max_translation_step_m,
      {.unit = "m", .doc = "largest target move in one tick", .min = 0.0, .min_exclusive = true});
  v.number("max_rotation_step_rad", c.max_rotation_step_rad,
           {.unit = "rad",
            .doc = "largest target rotation in one tick",
            .min = 0.0,
            .min_exclusive = true});
  numbers(v, "workspace_min_m", c.workspace_min_m,
          {.unit = "m", .doc = "workspace box, low corner in base_link"});
  numbers(v, "workspace_max_m", c.workspace_max_m,
          {.unit = "m", .doc = "workspace box, high corner in base_link"});
}

void visit_compensation(ConfigVisitor& v, CompensationConfig& c) {
  choice(v, "mode", c.mode, kCompensationModeNames,
         {.doc = "none, static (Eq. 8 + reversal boost), adaptive (the law per joint on the "
                 "output encoder), both"});
  choice(v, "amplitude", c.params.amplitude_source, kAmplitudeSourceNames,
         {.doc = "configured (amplitude_m) or estimated from the last whole cycle"});
  v.number(
      "amplitude_m", c.params.amplitude_m,
      {.unit = "m", .doc = "amplitude for the table (estimated: until a cycle ends)", .min = 0.0});
  v.section("axes", [&](ConfigVisitor& s) { visit_compensated_axes(s, c.axes); });
  v.number(
      "reversal_threshold_m", c.params.reversal_threshold_m,
      {.unit = "m", .doc = "travel back from an extreme that counts as a reversal", .min = 0.0});
  v.number("max_rate_m_s", c.params.max_rate_m_s,
           {.unit = "m/s",
            .doc = "fastest change of X_c (k's switch at a reversal is slewed)",
            .min = 0.0,
            .min_exclusive = true});
  v.section("adaptive", [&](ConfigVisitor& s) { visit_adaptive(s, c); });
  v.section("reversal_boost", [&](ConfigVisitor& s) {
    s.boolean("enabled", c.reversal.enabled,
              {.doc = "static, both: the highest profile velocity/acceleration after a motor's "
                      "reversal until the cable is taken up; refused with "
                      "controller.profile_velocity_rad_s 0 (already the highest)"});
    numbers(s, "takeup_rad", c.reversal.takeup_rad,
            {.unit = "rad",
             .doc = "motor travel after a reversal that takes the cable up",
             .min = 0.0});
    s.number(
        "reversal_threshold_rad", c.reversal.reversal_threshold_rad,
        {.unit = "rad", .doc = "goal travel back that counts as a motor reversal", .min = 0.0});
  });
}

void visit_wrench(ConfigVisitor& v, core::WrenchFilterParams& c) {
  integer(v, "tare_samples", c.tare_samples,
          {.doc = "readings averaged into the bias when following begins (0: none)",
           .min = 0,
           .max = 100000});
  v.number("tool_mass_kg", c.tool_mass_kg,
           {.unit = "kg", .doc = "mass carried by the sensor (gravity compensation)", .min = 0.0});
  numbers(v, "tool_com_m", c.sensor_p_com_m,
          {.unit = "m", .doc = "its centre of mass in ft_sensor"});
  v.number(
      "cutoff_hz", c.cutoff_hz,
      {.unit = "Hz", .doc = "first-order low-pass corner (0: none)", .min = 0.0, .live = true});
  v.number("force_deadband_N", c.force_deadband_N,
           {.unit = "N", .doc = "force magnitude treated as zero", .min = 0.0, .live = true});
  v.number("torque_deadband_Nm", c.torque_deadband_Nm,
           {.unit = "N·m", .doc = "torque magnitude treated as zero", .min = 0.0, .live = true});
}

void visit_impedance(ConfigVisitor& v, ImpedanceConfig& c) {
  v.boolean("enabled", c.enabled, {.doc = "add X_f of Eq. 9 to the trajectory"});
  switches(v, "axes", c.params.axis_enabled,
           {.doc = "per axis x y z rx ry rz (base_link), 1 = compliant"});
  numbers(v, "mass", c.params.mass,
          {.unit = "kg, kg·m²",
           .doc = "M per axis (paper 0.0008258 → 0.8258 kg)",
           .min = 0.0,
           .min_exclusive = true,
           .live = true});
  numbers(
      v, "damping", c.params.damping,
      {.unit = "N·s/m, N·m·s/rad", .doc = "D per axis (paper D × 1000)", .min = 0.0, .live = true});
  numbers(v, "stiffness", c.params.stiffness,
          {.unit = "N/m, N·m/rad", .doc = "K per axis (paper K × 1000)", .min = 0.0, .live = true});
  v.number("max_displacement_m", c.params.max_displacement_m,
           {.unit = "m", .doc = "bound on each translational X_f", .min = 0.0});
  v.number("max_rotation_rad", c.params.max_rotation_rad,
           {.unit = "rad", .doc = "bound on each rotational X_f", .min = 0.0});
}

}  // namespace teleop::app
