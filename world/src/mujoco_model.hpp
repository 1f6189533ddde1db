// Private to libdmptk_world: MuJoCo models owned by unique_ptr, loaded from MJCF text.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace dmptk::mujoco {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// MuJoCo's warnings (printed on standard output, where they would corrupt the
// tables) switched off, once per process; callers read mjData's counters instead.
void silence_warnings();

// The model of the MJCF text `xml` as if read from the file `name`; throws
// Error(source) when MuJoCo rejects it.
ModelPtr load(const std::string& xml, const std::string& name, const std::string& source);

// The id of the element `name` of type `type` (mjOBJ_...) that our own model text has;
// its absence is an internal error.
int id(const mjModel* m, int type, const std::string& name);

// Cubic Hermite interpolant on one step of length h: the value at u in [0, 1], and its
// derivative in time (how the simulations read a trajectory table between its samples).
inline double hermite(double u, double h, double y0, double v0, double y1, double v1) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * y0 + (u3 - 2 * u2 + u) * h * v0 + (3 * u2 - 2 * u3) * y1 +
         (u3 - u2) * h * v1;
}
inline double hermite_rate(double u, double h, double y0, double v0, double y1, double v1) {
  const double u2 = u * u;
  return ((6 * u2 - 6 * u) * (y0 - y1) + (3 * u2 - 4 * u + 1) * h * v0 +
          (3 * u2 - 2 * u) * h * v1) /
         h;
}

}  // namespace dmptk::mujoco
