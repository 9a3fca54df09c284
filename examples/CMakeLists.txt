# Thin example programs over the library: parse the command line, build a
# scenario, run it through the core's runner, print the report.
find_package(CLI11 REQUIRED)

add_library(soccerbiped_example_common STATIC common/example_cli.cpp)
target_include_directories(soccerbiped_example_common PUBLIC common)
target_link_libraries(soccerbiped_example_common PUBLIC soccerbiped_builtin_backends soccerbiped_program_support CLI11::CLI11
  PRIVATE fmt::fmt)

add_executable(soccerbiped-walk walk/main.cpp)
target_link_libraries(soccerbiped-walk PRIVATE soccerbiped_example_common)
install(TARGETS soccerbiped-walk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

foreach(_skill dribble kick)
  add_executable(soccerbiped-${_skill} ${_skill}/main.cpp)
  target_link_libraries(soccerbiped-${_skill} PRIVATE soccerbiped_example_common)
  install(TARGETS soccerbiped-${_skill} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()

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
  eval/summary.cpp
  eval/trial_record.cpp
  eval/trial_seed.cpp
  eval/walk_push.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_eval_ranges.cpp)
target_include_directories(soccerbiped_eval PUBLIC eval)
target_link_libraries(soccerbiped_eval PUBLIC SoccerBiped::core soccerbiped_program_support nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE fmt::fmt)
target_compile_options(soccerbiped_eval PRIVATE -Wall -Wextra -Wpedantic)

add_executable(soccerbiped-eval eval/main.cpp)
target_link_libraries(soccerbiped-eval PRIVATE soccerbiped_eval soccerbiped_example_common fmt::fmt)
install(TARGETS soccerbiped-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
