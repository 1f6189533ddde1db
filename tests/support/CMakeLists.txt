# Helpers of the CLI tests (not installed).
add_executable(table-diff table-diff.cpp)
add_executable(traj-compare traj-compare.cpp)
target_link_libraries(traj-compare PRIVATE dmptk)
