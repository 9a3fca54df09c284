# SoccerBiped::ode — the adapter over ODE. ODE headers stay in src/.
add_library(soccerbiped_ode src/ode_world.cpp)
add_library(SoccerBiped::ode ALIAS soccerbiped_ode)
set_target_properties(soccerbiped_ode PROPERTIES EXPORT_NAME ode OUTPUT_NAME soccerbiped_ode)
target_include_directories(soccerbiped_ode PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(soccerbiped_ode PUBLIC SoccerBiped::core PRIVATE SoccerBiped::engine_ode)
target_compile_options(soccerbiped_ode PRIVATE -Wall -Wextra)

install(TARGETS soccerbiped_ode EXPORT SoccerBiped_odeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT SoccerBiped_odeTargets NAMESPACE SoccerBiped::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/SoccerBiped)
