# Imported targets for the physics engines, shared by the build tree and the
# installed package config (imported targets cannot be exported, so both
# recreate them here). Guarded by if(NOT TARGET) because imported targets are
# directory-scoped.
#
#   soccerbiped_find_ode([FATAL])     -> SoccerBiped::engine_ode
#   soccerbiped_find_bullet([FATAL])  -> SoccerBiped::engine_bullet (double precision)
#   soccerbiped_find_mujoco([FATAL])  -> SoccerBiped::engine_mujoco
#
# Without FATAL a missing engine leaves the target undefined and sets
# SOCCERBIPED_<ENGINE>_ERROR to the reason.

function(soccerbiped_find_ode)
  if(TARGET SoccerBiped::engine_ode)
    return()
  endif()
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(SB_ODE QUIET IMPORTED_TARGET GLOBAL ode>=0.16)
  endif()
  if(NOT SB_ODE_FOUND)
    set(_msg "ODE >= 0.16 not found through pkg-config. Install the Debian package 'libode-dev' (and 'pkg-config'), or configure with -DSOCCERBIPED_WITH_ODE=OFF.")
    if("FATAL" IN_LIST ARGN)
      message(FATAL_ERROR "${_msg}")
    endif()
    set(SOCCERBIPED_ODE_ERROR "${_msg}" PARENT_SCOPE)
    return()
  endif()
  add_library(SoccerBiped::engine_ode INTERFACE IMPORTED GLOBAL)
  set_target_properties(SoccerBiped::engine_ode PROPERTIES INTERFACE_LINK_LIBRARIES PkgConfig::SB_ODE)
endfunction()

function(soccerbiped_find_bullet)
  if(TARGET SoccerBiped::engine_bullet)
    return()
  endif()
  # CONFIG mode: CMake's own FindBullet module would pick the float libraries.
  find_package(Bullet QUIET CONFIG CONFIGS BulletConfig-float64.cmake)
  set(_msg "double-precision Bullet (BulletConfig-float64.cmake) not found. Install the Debian package 'libbullet-dev', or configure with -DSOCCERBIPED_WITH_BULLET=OFF.")
  if(NOT Bullet_FOUND)
    if("FATAL" IN_LIST ARGN)
      message(FATAL_ERROR "${_msg}")
    endif()
    set(SOCCERBIPED_BULLET_ERROR "${_msg}" PARENT_SCOPE)
    return()
  endif()
  set(_libs "")
  foreach(_l IN LISTS BULLET_LIBRARIES)
    find_library(SB_BULLET_LIB_${_l} NAMES ${_l} HINTS "${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS}")
    if(NOT SB_BULLET_LIB_${_l})
      if("FATAL" IN_LIST ARGN)
        message(FATAL_ERROR "Bullet library ${_l} not found. ${_msg}")
      endif()
      set(SOCCERBIPED_BULLET_ERROR "Bullet library ${_l} not found. ${_msg}" PARENT_SCOPE)
      return()
    endif()
    list(APPEND _libs "${SB_BULLET_LIB_${_l}}")
  endforeach()
  string(REPLACE "-D" "" _defs "${BULLET_DEFINITIONS}")
  if(NOT _defs MATCHES "BT_USE_DOUBLE_PRECISION")
    message(FATAL_ERROR "Bullet config does not define BT_USE_DOUBLE_PRECISION; SoccerBiped needs the float64 build.")
  endif()
  add_library(SoccerBiped::engine_bullet INTERFACE IMPORTED GLOBAL)
  set_target_properties(SoccerBiped::engine_bullet PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "${_defs}"
    INTERFACE_LINK_LIBRARIES "${_libs}")
endfunction()

function(soccerbiped_find_mujoco)
  if(TARGET SoccerBiped::engine_mujoco)
    return()
  endif()
  # Header and library directly: Debian's mujocoConfig.cmake names an include
  # directory of qhull that libmujoco-dev does not install.
  find_path(SB_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(SB_MUJOCO_LIBRARY NAMES mujoco)
  if(NOT SB_MUJOCO_INCLUDE_DIR OR NOT SB_MUJOCO_LIBRARY)
    set(_msg "MuJoCo (mujoco/mujoco.h, libmujoco) not found. Install the Debian package 'libmujoco-dev', or configure with -DSOCCERBIPED_WITH_MUJOCO=OFF.")
    if("FATAL" IN_LIST ARGN)
      message(FATAL_ERROR "${_msg}")
    endif()
    set(SOCCERBIPED_MUJOCO_ERROR "${_msg}" PARENT_SCOPE)
    return()
  endif()
  add_library(SoccerBiped::engine_mujoco INTERFACE IMPORTED GLOBAL)
  set_target_properties(SoccerBiped::engine_mujoco PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${SB_MUJOCO_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${SB_MUJOCO_LIBRARY}")
endfunction()
