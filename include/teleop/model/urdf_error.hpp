#pragma once
// The one error a robot description raises at set-up: it names the file, the joint or link, and
// the property that does not fit.

#include <stdexcept>
#include <string>

namespace teleop::model {

class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace teleop::model
