add_library(dmptk SHARED
  src/ballistics.cpp
  src/camera.cpp
  src/cli.cpp
  src/cmaes.cpp
  src/cup.cpp
  src/database.cpp
  src/differentiate.cpp
  src/dmp.cpp
  src/example_cache.cpp
  src/environment.cpp
  src/error.cpp
  src/fit.cpp
  src/generalize.cpp
  src/gp.cpp
  src/hull.cpp
  src/io.cpp
  src/kinematics.cpp
  src/manifold.cpp
  src/policy_search.cpp
  src/power.cpp
  src/rng.cpp
  src/rollouts.cpp
  src/rollout.cpp
  src/table.cpp
  src/table_io.cpp
  src/theta.cpp
  src/throw_plan.cpp
  src/throwing.cpp
  src/tracking.cpp
  src/trajectory.cpp
)
add_library(dmptk::dmptk ALIAS dmptk)
target_include_directories(dmptk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(dmptk PUBLIC Eigen3::Eigen PRIVATE Ceres::ceres ${urdfdom_LIBRARIES})
target_include_directories(dmptk SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(dmptk PRIVATE DMPTK_VERSION="${PROJECT_VERSION}"
  DMPTK_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
set_target_properties(dmptk PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
# Keep Ceres' (static) symbols out of libdmptk's dynamic symbol table, and drop
# unneeded shared libraries: a tool's start-up is mostly the dynamic loader's work.
target_link_options(dmptk PRIVATE -Wl,--exclude-libs,ALL -Wl,--as-needed -Wl,-O1)
