# Generator of the shipped demonstrations (data/demos); not installed.
add_executable(dmptk-make-demos demos/make-demos.cpp)
target_link_libraries(dmptk-make-demos PRIVATE dmptk)
