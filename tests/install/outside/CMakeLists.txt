cmake_minimum_required(VERSION 3.25)
project(dmptk_outside LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(dmptk REQUIRED)
# The method library alone: it must link without the world's urdfdom.
add_executable(outside main.cpp)
target_link_libraries(outside PRIVATE dmptk::dmptk)
# The simulated world, over it.
add_executable(outside-world world.cpp)
target_link_libraries(outside-world PRIVATE dmptk::world)
