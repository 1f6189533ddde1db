# libdmptk, the method library (dmptk::dmptk): tables, the DMP, fitting,
# generalization, the database, the learners and the environment protocol.
# Its layers are folders (core <- dmp <- generalize <- learn, doc/design.md §2);
# it knows neither the simulated world (world/) nor the command line (tools/common/).
#
# One set of object files (dmptk_objects, position independent) makes both the shared
# libdmptk, for the Python module and library users, and a static one (dmptk_static, not
# installed) that the tools link: their start-up is then not the dynamic loader's work of
# finding and relocating libdmptk (doc/design.md §2, "Linking").
add_library(dmptk_headers INTERFACE)  # the build's usage requirements, for the objects and tools
target_include_directories(dmptk_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dmptk_headers INTERFACE Eigen3::Eigen)
add_library(dmptk_objects OBJECT
  src/core/ceres_module.cpp
  src/core/checksum.cpp
  src/core/differentiate.cpp
  src/core/error.cpp
  src/core/io.cpp
  src/core/rng.cpp
  src/core/table.cpp
  src/core/table_io.cpp
  src/core/trajectory.cpp
  src/dmp/dmp.cpp
  src/dmp/fit.cpp
  src/dmp/integrator.cpp
  src/dmp/orientation.cpp
  src/dmp/pose.cpp
  src/dmp/quaternion.cpp
  src/dmp/responses.cpp
  src/dmp/stepper.cpp
  src/dmp/theta.cpp
  src/generalize/database.cpp
  src/generalize/example_cache.cpp
  src/generalize/generalize.cpp
  src/generalize/gp.cpp
  src/generalize/hull.cpp
  src/learn/cmaes.cpp
  src/learn/environment.cpp
  src/learn/evaluation.cpp
  src/learn/goal.cpp
  src/learn/manifold.cpp
  src/learn/policy_search.cpp
  src/learn/power.cpp
  src/learn/rollout_log.cpp
  src/learn/subspace_model.cpp
  src/learn/search.cpp
  src/learn/target.cpp
)
target_include_directories(dmptk_objects PRIVATE internal)
target_link_libraries(dmptk_objects PUBLIC dmptk_headers)
add_library(dmptk SHARED $<TARGET_OBJECTS:dmptk_objects>)
add_library(dmptk::dmptk ALIAS dmptk)
target_include_directories(dmptk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(dmptk PUBLIC Eigen3::Eigen PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(dmptk PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
# Drop unneeded shared libraries: a tool's start-up is mostly the dynamic loader's work.
target_link_options(dmptk PRIVATE -Wl,--as-needed -Wl,-O1)
add_library(dmptk_static STATIC $<TARGET_OBJECTS:dmptk_objects>)
target_link_libraries(dmptk_static PUBLIC dmptk_headers ${CMAKE_DL_LIBS})

# libdmptk_ceres.so, the parts of libdmptk that call Ceres Solver (the ceres fit, the GP's
# hyperparameter search), a module that libdmptk loads beside itself when first called
# (internal/ceres_module.hpp), so that Ceres and its ~20 shared libraries are not loaded at
# every tool's start-up. Whatever links libdmptk and may fit with ceres or optimise a GP
# must also depend on it: add_dependencies(<target> dmptk_ceres). The module does not link
# libdmptk (a tool holding the static one would load a second copy): it uses only headers, and
# libdmptk passes what else it needs through its interface.
add_library(dmptk_ceres MODULE src/dmp/fit_ceres.cpp src/generalize/gp_ceres.cpp)
target_include_directories(dmptk_ceres PRIVATE internal)
target_link_libraries(dmptk_ceres PRIVATE dmptk_headers Ceres::ceres)
# Keep Ceres' (static) symbols out of the module's dynamic symbol table.
target_link_options(dmptk_ceres PRIVATE -Wl,--exclude-libs,ALL -Wl,--as-needed -Wl,-O1)
if(NOT DMPTK_FUZZ)  # clang's sanitizer runtimes leave shared objects undefined references
  target_link_options(dmptk_ceres PRIVATE -Wl,--no-undefined)  # nothing from libdmptk
endif()
