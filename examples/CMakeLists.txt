# Thin example programs over the library: parse the command line, build a
# scenario, run it through the core's runner, print the report.
find_package(CLI11 REQUIRED)

add_library(soccerbiped_example_common STATIC common/example_cli.cpp)
target_include_directories(soccerbiped_example_common PUBLIC common)
target_link_libraries(soccerbiped_example_common PUBLIC soccerbiped_builtin_backends CLI11::CLI11 PRIVATE fmt::fmt)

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
