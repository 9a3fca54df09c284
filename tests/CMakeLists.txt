find_package(Catch2 2 REQUIRED)
include(Catch)

# Shared test helpers: the catch2 main and the list of built backends.
add_library(soccerbiped_test_main STATIC support/catch_main.cpp)
target_link_libraries(soccerbiped_test_main PUBLIC Catch2::Catch2)

# ---- unit tests: the core only, no engine -------------------------------
add_executable(soccerbiped_unit_tests
  unit/test_ball.cpp
  unit/test_character_loader.cpp
  unit/test_kinematics.cpp
  unit/test_pd_servo.cpp
  unit/test_registry.cpp)
target_link_libraries(soccerbiped_unit_tests PRIVATE soccerbiped_test_main SoccerBiped::core
  nlohmann_json::nlohmann_json)
target_compile_definitions(soccerbiped_unit_tests PRIVATE
  SOCCERBIPED_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/libsoccerbiped/data")
catch_discover_tests(soccerbiped_unit_tests TEST_PREFIX "unit: " PROPERTIES LABELS unit)

# ---- backend contract suite: the same tests on every built backend -------
add_library(soccerbiped_test_support STATIC support/test_backends.cpp support/test_models.cpp)
target_include_directories(soccerbiped_test_support PUBLIC support)
target_link_libraries(soccerbiped_test_support PUBLIC soccerbiped_builtin_backends)

add_executable(soccerbiped_contract_tests
  contract/test_ball_contract.cpp
  contract/test_character_contract.cpp
  contract/test_torque_contract.cpp)
target_link_libraries(soccerbiped_contract_tests PRIVATE soccerbiped_test_main soccerbiped_test_support)
catch_discover_tests(soccerbiped_contract_tests TEST_PREFIX "contract: " PROPERTIES LABELS contract)

# ---- scenario tests: the real controllers for seconds to minutes -----------
add_executable(soccerbiped_scenario_tests scenario/test_walk_scenarios.cpp)
target_link_libraries(soccerbiped_scenario_tests PRIVATE soccerbiped_test_main soccerbiped_test_support)
catch_discover_tests(soccerbiped_scenario_tests TEST_PREFIX "scenario: " PROPERTIES LABELS scenario)

# ---- the installed package, used from an out-of-tree consumer -------------
if(SOCCERBIPED_PACKAGE_TEST)
  string(REPLACE ";" "," _sb_components "${SOCCERBIPED_BUILT_COMPONENTS}")
  add_test(NAME "package: install and build an out-of-tree consumer"
    COMMAND ${CMAKE_COMMAND}
      -DSB_BUILD_DIR=${PROJECT_BINARY_DIR}
      -DSB_CONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
      -DSB_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package
      -DSB_COMPONENTS=${_sb_components}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer_test.cmake)
  set_tests_properties("package: install and build an out-of-tree consumer" PROPERTIES LABELS package)
endif()
