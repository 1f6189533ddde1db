#include "common/world_options.hpp"

#include "common/cli.hpp"

#include <string>

namespace dmptk::cli {

Ball parse_ball(std::string_view option, std::string_view text) {
  Ball ball;
  for (const auto& [key, value] : parse_assignments(option, text)) {
    if (!(value > 0)) throw_usage(std::string(option) + ": " + key + " must be positive");
    if (key == "mass")
      ball.mass = value;
    else if (key == "diameter")
      ball.diameter = value;
    else if (key == "cd")
      ball.drag_coefficient = value;
    else if (key == "rho")
      ball.air_density = value;
    else
      throw_usage(std::string(option) + ": unknown key '" + key + "' (mass, diameter, cd, rho)");
  }
  return ball;
}

}  // namespace dmptk::cli
