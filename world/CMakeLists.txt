# libdmptk_world (dmptk::world): the simulated world of the tools throw-sim,
# track-ball and cup-sim: robot kinematics from a URDF (urdfdom), the throw,
# ballistics, the camera and tracker, the ball in a cup, and the dynamic
# throw (MuJoCo), and pictures of roll-outs (MuJoCo's renderer on an EGL context
# of Mesa's software rasteriser; PNG with zlib). It builds on libdmptk;
# libdmptk never includes it. As libdmptk, one set of objects makes the shared library and a
# static one for the tools (dmptk_world_static, over dmptk_static).
add_library(dmptk_world_objects OBJECT
  src/ballistics.cpp
  src/camera.cpp
  src/cup.cpp
  src/cup_mujoco.cpp
  src/dynamic_throw.cpp
  src/kinematics.cpp
  src/mjcf.cpp
  src/mujoco_model.cpp
  src/outcome.cpp
  src/pictures.cpp
  src/png.cpp
  src/render.cpp
  src/throw_plan.cpp
  src/throwing.cpp
  src/tracking.cpp
)
# Pictures: EGL (libglvnd's libEGL, Debian's libegl-dev) and zlib.
find_path(EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
find_library(EGL_LIBRARY EGL REQUIRED)
find_package(ZLIB REQUIRED)
target_include_directories(dmptk_world_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(dmptk_world_objects PRIVATE ${PROJECT_SOURCE_DIR}/libcore/internal)
target_include_directories(dmptk_world_objects SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS}
                           ${EGL_INCLUDE_DIR})
target_link_libraries(dmptk_world_objects PUBLIC dmptk_headers PRIVATE Ceres::ceres dmptk_mujoco
                      ZLIB::ZLIB)
set(DMPTK_WORLD_DEPS Ceres::ceres ${urdfdom_LIBRARIES} dmptk_mujoco ${EGL_LIBRARY} ZLIB::ZLIB)
add_library(dmptk_world SHARED $<TARGET_OBJECTS:dmptk_world_objects>)
add_library(dmptk::world ALIAS dmptk_world)
target_include_directories(dmptk_world PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(dmptk_world PUBLIC dmptk PRIVATE ${DMPTK_WORLD_DEPS})
set_target_properties(dmptk_world PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
                      EXPORT_NAME world)
target_link_options(dmptk_world PRIVATE -Wl,--exclude-libs,ALL -Wl,--as-needed -Wl,-O1)
add_library(dmptk_world_static STATIC $<TARGET_OBJECTS:dmptk_world_objects>)
target_include_directories(dmptk_world_static PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dmptk_world_static PUBLIC dmptk_static ${DMPTK_WORLD_DEPS})
