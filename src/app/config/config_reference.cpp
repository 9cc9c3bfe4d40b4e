#include <teleop/app/config/config_sections.hpp>

namespace teleop::app {

void visit_reference(ConfigVisitor& v, core::ReferenceParams& c) {
  choice(
      v, "waveform", c.waveform, kWaveformNames,
      {.doc = "built-in reference: hold, sine, square, triangle (the paper's zigzag), step, chirp, "
              "multisine"});
  choice(v, "motion", c.motion, kReferenceMotionNames,
         {.doc = "translation (along axis, amplitude_m) or rotation (about axis, amplitude_rad)"});
  v.number("amplitude_m", c.amplitude_m,
           {.unit = "m", .doc = "peak displacement from the home pose", .min = 0.0, .max = 1.0});
  v.number("amplitude_rad", c.amplitude_rad,
           {.unit = "rad", .doc = "peak rotation (motion: rotation)", .min = 0.0, .max = 3.14});
  v.number("offset_m", c.offset_m, {.unit = "m", .doc = "constant added (translation)"});
  v.number("offset_rad", c.offset_rad, {.unit = "rad", .doc = "constant added (rotation)"});
  v.number("angular_frequency_rad_s", c.angular_frequency_rad_s,
           {.unit = "rad/s", .doc = "angular frequency omega", .min = 0.0, .max = 1000.0});
  v.number("phase_rad", c.phase_rad, {.unit = "rad", .doc = "phase at the start"});
  v.number(
      "start_s", c.start_s,
      {.unit = "s", .doc = "time after entering following when the signal starts", .min = 0.0});
  v.number("ramp_in_s", c.ramp_in_s,
           {.unit = "s", .doc = "raised-cosine fade-in after the start (0: none)", .min = 0.0});
  v.number(
      "chirp_final_angular_frequency_rad_s", c.chirp_final_angular_frequency_rad_s,
      {.unit = "rad/s", .doc = "chirp: omega at the end of the sweep", .min = 0.0, .max = 1000.0});
  v.number("chirp_duration_s", c.chirp_duration_s,
           {.unit = "s", .doc = "chirp: sweep time (omega held after)", .min = 0.0});
  v.section("multisine", [&](ConfigVisitor& s) {
    s.numbers("weights", c.multisine_weights,
              {.doc = "multisine: each component's weight (times the amplitude)"});
    s.numbers(
        "angular_frequency_rad_s", c.multisine_angular_frequency_rad_s,
        {.unit = "rad/s", .doc = "multisine: each component's omega", .min = 0.0, .max = 1000.0});
    s.numbers("phase_rad", c.multisine_phase_rad,
              {.unit = "rad", .doc = "multisine: each component's phase at the start"});
  });
  numbers(v, "axis", c.base_axis,
          {.doc = "direction of the displacement in base_link [x, y, z]; normalised on load",
           .normalise = true});
}

}  // namespace teleop::app
