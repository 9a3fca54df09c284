# Thin example programs over the library: parse the command line, build a
# scenario, run it through the core's runner, print the report.
find_package(CLI11 REQUIRED)

add_library(soccerbiped_example_common STATIC common/example_cli.cpp)
target_include_directories(soccerbiped_example_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/common>)
target_link_libraries(soccerbiped_example_common PUBLIC soccerbiped_program_support CLI11::CLI11
  PRIVATE fmt::fmt)

if(SOCCERBIPED_BUILD_VIEWER)
  if(NOT (glfw3_FOUND AND OPENGL_FOUND AND PNG_FOUND))
    message(FATAL_ERROR "SOCCERBIPED_BUILD_VIEWER is ON but GLFW, OpenGL or libpng is missing: "
      "install libglfw3-dev libgl-dev libpng-dev (Debian), or configure with -DSOCCERBIPED_BUILD_VIEWER=OFF")
  endif()
  add_subdirectory(viewer)
endif()

# ---- soccerbiped-eval: seeded batch evaluation (issue 7) ------------------
# The tool's parts are a library so the tests can drive them without the CLI.
find_package(Threads REQUIRED)
set(SB_EMBED_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/eval/ranges.json)
set(SB_EMBED_SYMBOL kEvalRangesJson)
file(READ ${SB_EMBED_SOURCE} SB_EMBED_TEXT)
configure_file(${PROJECT_SOURCE_DIR}/libsoccerbiped/src/embedded_data.cpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_eval_ranges.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SB_EMBED_SOURCE})

add_library(soccerbiped_eval STATIC
  eval/batch.cpp
  eval/families.cpp
  eval/footsteps.cpp
  eval/progress.cpp
  eval/push_bisect.cpp
  eval/soccer_families.cpp
  eval/pushed_walk.cpp
  eval/ranges.cpp
  eval/run_overrides.cpp
  eval/slurm_launcher.cpp
  eval/summary.cpp
  eval/trial_record.cpp
  eval/trial_seed.cpp
  eval/walk_push.cpp
  eval/walk_speed.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_eval_ranges.cpp)
target_include_directories(soccerbiped_eval PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/eval>)
target_link_libraries(soccerbiped_eval PUBLIC SoccerBiped::core soccerbiped_program_support nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE fmt::fmt)
target_compile_options(soccerbiped_eval PRIVATE -Wall -Wextra -Wpedantic)

# ---- SoccerBiped::programs: the programs as functions over a registry -------
# (soccerbiped/programs/programs.hpp), so that a user's main with its own
# backend gets the same command lines; the programs below are such mains.
add_library(soccerbiped_programs STATIC
  walk/walk_program.cpp kick/kick_program.cpp dribble/dribble_program.cpp eval/eval_program.cpp
  programs/builtin_backends.cpp)
add_library(SoccerBiped::programs ALIAS soccerbiped_programs)
set_target_properties(soccerbiped_programs PROPERTIES EXPORT_NAME programs OUTPUT_NAME soccerbiped_programs)
target_include_directories(soccerbiped_programs
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/programs/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(soccerbiped_programs PUBLIC SoccerBiped::core
  PRIVATE soccerbiped_example_common soccerbiped_eval fmt::fmt)
foreach(_engine IN LISTS SOCCERBIPED_BUILT_ENGINES)
  target_link_libraries(soccerbiped_programs PRIVATE SoccerBiped::${_engine})
endforeach()
target_compile_options(soccerbiped_programs PRIVATE -Wall -Wextra)

foreach(_program walk kick dribble eval)
  add_executable(soccerbiped-${_program} ${_program}/main.cpp)
  target_link_libraries(soccerbiped-${_program} PRIVATE soccerbiped_programs)
  install(TARGETS soccerbiped-${_program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()

# ---- soccerbiped-optimize: CMA-ES (pagmo2) over walk and skill files -------
find_package(Pagmo 2.18 QUIET)
if(Pagmo_FOUND)
  add_library(soccerbiped_optimize STATIC
    optimize/candidate_runs.cpp optimize/history.cpp optimize/history_plot.cpp optimize/objective.cpp
    optimize/search.cpp optimize/study.cpp optimize/text_file.cpp optimize/validation.cpp)
  target_include_directories(soccerbiped_optimize PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/optimize)
  target_link_libraries(soccerbiped_optimize PUBLIC soccerbiped_eval PRIVATE Pagmo::pagmo fmt::fmt)
  target_compile_options(soccerbiped_optimize PRIVATE -Wall -Wextra)
  add_executable(soccerbiped-optimize optimize/optimize_program.cpp)
  target_link_libraries(soccerbiped-optimize PRIVATE soccerbiped_optimize soccerbiped_programs soccerbiped_example_common fmt::fmt)
  install(TARGETS soccerbiped-optimize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
else()
  message(STATUS "pagmo2 not found: soccerbiped-optimize is not built (Debian: libpagmo-dev)")
endif()

install(TARGETS soccerbiped_programs soccerbiped_example_common soccerbiped_eval soccerbiped_program_support
  EXPORT SoccerBiped_programsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY programs/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT SoccerBiped_programsTargets NAMESPACE SoccerBiped::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/SoccerBiped)
