# SoccerBiped::contract — the backend contract suite as a library: a user's
# program runs it on its own registry (contract/contract.hpp). Catch2 is
# header-only and compiled in, so users need no Catch2 of their own.
find_package(Catch2 2 REQUIRED)
add_library(soccerbiped_contract STATIC
  src/run.cpp
  src/checks/ball_checks.cpp
  src/checks/character_checks.cpp
  src/checks/penalty_checks.cpp
  src/checks/torque_checks.cpp
  src/checks/world_rules_checks.cpp
  src/support/ball_drop.cpp
  src/support/test_models.cpp)
add_library(SoccerBiped::contract ALIAS soccerbiped_contract)
set_target_properties(soccerbiped_contract PROPERTIES EXPORT_NAME contract OUTPUT_NAME soccerbiped_contract)
target_include_directories(soccerbiped_contract
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src src/support $<TARGET_PROPERTY:Catch2::Catch2,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(soccerbiped_contract PUBLIC SoccerBiped::core)
target_compile_options(soccerbiped_contract PRIVATE -Wall -Wextra)

install(TARGETS soccerbiped_contract EXPORT SoccerBiped_contractTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT SoccerBiped_contractTargets NAMESPACE SoccerBiped::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/SoccerBiped)
