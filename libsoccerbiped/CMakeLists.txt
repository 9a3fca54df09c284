# The physics-agnostic core. Depends on Eigen (public), fmt and nlohmann_json.

set(SB_EMBED_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/data/characters/biped90.json)
file(READ ${SB_EMBED_SOURCE} SB_EMBED_TEXT)
configure_file(src/embedded_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SB_EMBED_SOURCE})

add_library(soccerbiped_core
  src/backend_registry.cpp
  src/ball.cpp
  src/character_loader.cpp
  src/character_model.cpp
  src/character_state.cpp
  src/data_error.cpp
  src/json_reader.cpp
  src/kinematics.cpp
  src/pd_servo.cpp
  src/world_config.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_data.cpp)
add_library(SoccerBiped::core ALIAS soccerbiped_core)
set_target_properties(soccerbiped_core PROPERTIES EXPORT_NAME core OUTPUT_NAME soccerbiped)
target_compile_features(soccerbiped_core PUBLIC cxx_std_17)
target_include_directories(soccerbiped_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(soccerbiped_core
  PUBLIC Eigen3::Eigen
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(soccerbiped_core PRIVATE -Wall -Wextra -Wpedantic)

install(TARGETS soccerbiped_core EXPORT SoccerBipedCoreTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/soccerbiped)
install(EXPORT SoccerBipedCoreTargets NAMESPACE SoccerBiped::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/SoccerBiped)
