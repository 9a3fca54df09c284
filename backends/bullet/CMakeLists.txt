# SoccerBiped::bullet — the adapter over Bullet. Bullet headers stay in src/.
add_library(soccerbiped_bullet src/bullet_world.cpp)
add_library(SoccerBiped::bullet ALIAS soccerbiped_bullet)
set_target_properties(soccerbiped_bullet PROPERTIES EXPORT_NAME bullet OUTPUT_NAME soccerbiped_bullet)
target_include_directories(soccerbiped_bullet PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(soccerbiped_bullet PUBLIC SoccerBiped::core PRIVATE SoccerBiped::engine_bullet)
target_compile_options(soccerbiped_bullet PRIVATE -Wall -Wextra)

install(TARGETS soccerbiped_bullet EXPORT SoccerBiped_bulletTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT SoccerBiped_bulletTargets NAMESPACE SoccerBiped::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/SoccerBiped)
