#include <teleop/app/config_sections.hpp>

namespace teleop::app {

void visit_reference(ConfigVisitor& v, core::ReferenceParams& c) {
  choice(v, "waveform", c.waveform, kWaveformNames,
         {.doc = "built-in reference: hold, sine, square, triangle (the paper's zigzag)"});
  v.number("amplitude_m", c.amplitude_m,
           {.unit = "m", .doc = "peak displacement from the home pose", .min = 0.0, .max = 1.0});
  v.number("angular_frequency_rad_s", c.angular_frequency_rad_s,
           {.unit = "rad/s", .doc = "angular frequency omega", .min = 0.0, .max = 1000.0});
  v.number(
      "start_s", c.start_s,
      {.unit = "s", .doc = "time after entering following when the signal starts", .min = 0.0});
  numbers(v, "axis", c.base_axis,
          {.doc = "direction of the displacement in base_link [x, y, z]; normalised on load",
           .normalise = true});
}

}  // namespace teleop::app
