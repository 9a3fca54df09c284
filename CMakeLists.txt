cmake_minimum_required(VERSION 3.16...3.25)
project(SoccerBiped VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Physics-based biped controllers that walk, dribble and kick a soccer ball")

option(SOCCERBIPED_WITH_ODE "Build the ODE backend (Debian: libode-dev)" ON)
option(SOCCERBIPED_WITH_BULLET "Build the Bullet backend (Debian: libbullet-dev)" ON)
option(SOCCERBIPED_WITH_MUJOCO "Build the MuJoCo backend (Debian: libmujoco-dev)" ON)
option(SOCCERBIPED_WITH_CONTRACT "Build the backend contract kit SoccerBiped::contract (Debian: catch2)" ON)
option(SOCCERBIPED_BUILD_EXAMPLES "Build the example programs" ON)
option(SOCCERBIPED_BUILD_TESTS "Build the tests" ON)
# The viewer (examples/viewer) is optional: ON by default when its libraries are found.
find_package(glfw3 3.3 QUIET)
find_package(OpenGL QUIET)
find_package(PNG QUIET)
if(glfw3_FOUND AND OPENGL_FOUND AND PNG_FOUND)
  set(_sb_viewer_default ON)
else()
  set(_sb_viewer_default OFF)
endif()
option(SOCCERBIPED_BUILD_VIEWER "Build soccerbiped-view (Debian: libglfw3-dev libgl-dev libpng-dev)" ${_sb_viewer_default})
option(SOCCERBIPED_PACKAGE_TEST "Add the install + out-of-tree consumer test" ON)
set(SOCCERBIPED_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(SOCCERBIPED_SANITIZE)
  add_compile_options(-fsanitize=${SOCCERBIPED_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SOCCERBIPED_SANITIZE})
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SoccerBipedEngines)
include(SoccerBipedBackend)

set(SOCCERBIPED_BUILT_COMPONENTS core)
set(SOCCERBIPED_BUILT_ENGINES)  # the backends among the components, for tests on every engine
add_subdirectory(libsoccerbiped)
if(SOCCERBIPED_WITH_ODE)
  soccerbiped_find_ode(FATAL)
  add_subdirectory(backends/ode)
  list(APPEND SOCCERBIPED_BUILT_COMPONENTS ode)
  list(APPEND SOCCERBIPED_BUILT_ENGINES ode)
endif()
if(SOCCERBIPED_WITH_BULLET)
  soccerbiped_find_bullet(FATAL)
  add_subdirectory(backends/bullet)
  list(APPEND SOCCERBIPED_BUILT_COMPONENTS bullet)
  list(APPEND SOCCERBIPED_BUILT_ENGINES bullet)
endif()
if(SOCCERBIPED_WITH_MUJOCO)
  soccerbiped_find_mujoco(FATAL)
  add_subdirectory(backends/mujoco)
  list(APPEND SOCCERBIPED_BUILT_COMPONENTS mujoco)
  list(APPEND SOCCERBIPED_BUILT_ENGINES mujoco)
endif()

if(SOCCERBIPED_WITH_CONTRACT)
  add_subdirectory(contract)
  list(APPEND SOCCERBIPED_BUILT_COMPONENTS contract)
endif()

# Every built backend, for the example programs and the tests.
configure_file(cmake/builtin_backends.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/soccerbiped_builtin_backends.hpp)
add_library(soccerbiped_builtin_backends INTERFACE)
target_include_directories(soccerbiped_builtin_backends INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(soccerbiped_builtin_backends INTERFACE SoccerBiped::core
  $<$<BOOL:${SOCCERBIPED_WITH_ODE}>:SoccerBiped::ode>
  $<$<BOOL:${SOCCERBIPED_WITH_BULLET}>:SoccerBiped::bullet>
  $<$<BOOL:${SOCCERBIPED_WITH_MUJOCO}>:SoccerBiped::mujoco>)

if(SOCCERBIPED_BUILD_EXAMPLES OR SOCCERBIPED_BUILD_TESTS)
  add_subdirectory(examples/support)
endif()
if(SOCCERBIPED_BUILD_EXAMPLES)
  add_subdirectory(examples)
  list(APPEND SOCCERBIPED_BUILT_COMPONENTS programs)
endif()
if(SOCCERBIPED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- package -------------------------------------------------------------
set(SOCCERBIPED_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/SoccerBiped)
configure_package_config_file(cmake/SoccerBipedConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/SoccerBipedConfig.cmake
  INSTALL_DESTINATION ${SOCCERBIPED_CONFIG_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SoccerBipedConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/SoccerBipedConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/SoccerBipedConfigVersion.cmake
  cmake/SoccerBipedEngines.cmake
  DESTINATION ${SOCCERBIPED_CONFIG_DIR})
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
