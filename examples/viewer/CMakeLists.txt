# soccerbiped-view: GLFW + fixed-function OpenGL, PNG frames via libpng.

# PNG files and the camera math, shared with the viewer's test.
add_library(soccerbiped_viewer_image STATIC rgb_image.cpp)
target_include_directories(soccerbiped_viewer_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(soccerbiped_viewer_image PUBLIC SoccerBiped::core PRIVATE PNG::PNG)

add_executable(soccerbiped-view
  main.cpp
  gl_window.cpp
  renderer.cpp
  scene.cpp
  trace_replay.cpp
  viewer_app.cpp)
target_link_libraries(soccerbiped-view PRIVATE soccerbiped_example_common soccerbiped_viewer_image
  glfw OpenGL::GL fmt::fmt)
install(TARGETS soccerbiped-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
