# The tools' common code, static libraries of the build (not installed):
# dmptk_cli, option parsing, the run wrapper and the learners' shared options,
# over libdmptk; dmptk_cli_world, the world tools' option values, over
# libdmptk_world. A tool links only what it uses. dmptk_cli names only libdmptk's headers: the
# tools link the static libdmptk, the Python module the shared one.
add_library(dmptk_cli STATIC common/cli.cpp common/learner.cpp)
target_include_directories(dmptk_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dmptk_cli PUBLIC dmptk_headers)
add_dependencies(dmptk_cli dmptk_ceres)  # loaded by libdmptk when a tool calls Ceres
target_compile_definitions(dmptk_cli PRIVATE DMPTK_VERSION="${PROJECT_VERSION}"
  DMPTK_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_library(dmptk_cli_world STATIC common/world_options.cpp)
target_link_libraries(dmptk_cli_world PUBLIC dmptk_cli dmptk_world_static)

set(DMPTK_METHOD_TOOLS dmp-fit dmp-run dmp-db dmp-generalize manifold-learn power-learn)
set(DMPTK_WORLD_TOOLS throw-sim track-ball cup-sim)
set(DMPTK_TOOLS ${DMPTK_METHOD_TOOLS} ${DMPTK_WORLD_TOOLS})
# Start-up (bench/README.md, "Start-up"): the tools hold libdmptk (and libdmptk_world) as
# static, position-independent code. The method tools, which load no other C++ library at
# start-up, also hold libstdc++ and libgcc, except with sanitizers (their runtimes need the
# shared ones); the world tools keep the shared libstdc++ that Ceres, urdfdom and MuJoCo use.
set(DMPTK_STATIC_RUNTIME $<NOT:$<OR:$<BOOL:${DMPTK_SANITIZE}>,$<BOOL:${DMPTK_FUZZ}>>>)
foreach(tool ${DMPTK_METHOD_TOOLS})
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE dmptk_cli dmptk_static)
  target_link_options(${tool} PRIVATE -Wl,--as-needed -Wl,-O1 -Wl,--gc-sections
                      $<${DMPTK_STATIC_RUNTIME}:-static-libstdc++ -static-libgcc>)
endforeach()
foreach(tool ${DMPTK_WORLD_TOOLS})
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE dmptk_cli_world)
  target_link_options(${tool} PRIVATE -Wl,--as-needed -Wl,-O1 -Wl,--gc-sections)
endforeach()
set(DMPTK_TOOLS ${DMPTK_TOOLS} PARENT_SCOPE)
add_custom_target(tools DEPENDS ${DMPTK_TOOLS})

# dmp-learn, the whole method (stages 1, 2, 3 and 5), is a sh script over the
# tools: configured into bin/ with the version; its target builds what it calls.
configure_file(dmp-learn.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/dmp-learn @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)
add_custom_target(dmp-learn DEPENDS dmp-generalize manifold-learn power-learn dmp-run dmp-db)
add_dependencies(tools dmp-learn)
install(PROGRAMS ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/dmp-learn DESTINATION bin)
if(EXISTS ${PROJECT_SOURCE_DIR}/share/completion/dmptk.bash)
  install(FILES ${PROJECT_SOURCE_DIR}/share/completion/dmptk.bash
          DESTINATION share/bash-completion/completions RENAME dmp-learn)
endif()
