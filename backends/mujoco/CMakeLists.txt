# SoccerBiped::mujoco — the adapter over MuJoCo. MuJoCo headers stay in src/.
add_library(soccerbiped_mujoco src/mujoco_world.cpp)
add_library(SoccerBiped::mujoco ALIAS soccerbiped_mujoco)
set_target_properties(soccerbiped_mujoco PROPERTIES EXPORT_NAME mujoco OUTPUT_NAME soccerbiped_mujoco)
target_include_directories(soccerbiped_mujoco PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(soccerbiped_mujoco PUBLIC SoccerBiped::core PRIVATE SoccerBiped::engine_mujoco)
target_compile_options(soccerbiped_mujoco PRIVATE -Wall -Wextra)

install(TARGETS soccerbiped_mujoco EXPORT SoccerBiped_mujocoTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT SoccerBiped_mujocoTargets NAMESPACE SoccerBiped::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/SoccerBiped)
