// Option values of the simulated world's tools (throw-sim, track-ball).
#pragma once

#include "dmptk/world/ballistics.hpp"

#include <string_view>

namespace dmptk::cli {

// "mass=M,diameter=D,cd=C,rho=R" (any of them): the ball and air of a flight.
Ball parse_ball(std::string_view option, std::string_view text);

}  // namespace dmptk::cli
