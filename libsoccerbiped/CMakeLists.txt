# The physics-agnostic core. Depends on Eigen (public), fmt and nlohmann_json.

# The default data files are compiled in, so the library works without them on disk.
set(SB_EMBEDDED_SOURCES "")
function(sb_embed file symbol)
  set(SB_EMBED_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/data/${file})
  set(SB_EMBED_SYMBOL ${symbol})
  file(READ ${SB_EMBED_SOURCE} SB_EMBED_TEXT)
  configure_file(src/embedded_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_${symbol}.cpp @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SB_EMBED_SOURCE})
  set(SB_EMBEDDED_SOURCES ${SB_EMBEDDED_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/embedded_${symbol}.cpp PARENT_SCOPE)
endfunction()
sb_embed(characters/biped90.json kBiped90Json)
sb_embed(characters/biped90_human_feet.json kBiped90HumanFeetJson)
sb_embed(controllers/walk.json kWalkJson)
sb_embed(controllers/walk4.json kWalk4StateJson)
sb_embed(controllers/walk_capture_point.json kWalkCapturePointJson)
sb_embed(controllers/dribble.json kDribbleJson)
sb_embed(controllers/kick.json kKickJson)

add_library(soccerbiped_core
  src/model/ball.cpp
  src/model/character_loader.cpp
  src/model/character_model.cpp
  src/model/character_state.cpp
  src/model/data_error.cpp
  src/model/heading.cpp
  src/model/json_reader.cpp
  src/model/json_text.cpp
  src/model/kinematics.cpp
  src/model/leg_ik.cpp
  src/model/penalty_contact.cpp
  src/model/shape.cpp
  src/world/backend_registry.cpp
  src/world/contact_rules.cpp
  src/world/penalty_ground.cpp
  src/world/world_config.cpp
  src/control/ball_impact.cpp
  src/control/balance_strategy.cpp
  src/control/capture_point_balance.cpp
  src/control/curve.cpp
  src/control/feedback_error_learning.cpp
  src/control/pd_servo.cpp
  src/control/fel_channels.cpp
  src/control/gait_fsm.cpp
  src/control/leg_joints.cpp
  src/control/pose_targets.cpp
  src/control/servo_bank.cpp
  src/control/simbicon_balance.cpp
  src/control/steering.cpp
  src/control/step_timing.cpp
  src/control/swing_trajectory.cpp
  src/control/target_pose.cpp
  src/control/walk_controller.cpp
  src/control/walk_controller_loader.cpp
  src/soccer/aim_window.cpp
  src/soccer/ball_approach.cpp
  src/soccer/ball_prediction.cpp
  src/soccer/footstep_dribble.cpp
  src/soccer/goal.cpp
  src/soccer/kick_step.cpp
  src/soccer/soccer_controller_loader.cpp
  src/soccer/soccer_task.cpp
  src/soccer/strike_aim.cpp
  src/sim/ball_recorder.cpp
  src/sim/command_schedule.cpp
  src/sim/fall_detector.cpp
  src/sim/kick_recorder.cpp
  src/sim/report_json.cpp
  src/sim/scenario.cpp
  src/sim/scenario_run.cpp
  src/sim/termination.cpp
  src/sim/trace_writer.cpp
  src/sim/walk_recorder.cpp
  ${SB_EMBEDDED_SOURCES})
add_library(SoccerBiped::core ALIAS soccerbiped_core)
set_target_properties(soccerbiped_core PROPERTIES EXPORT_NAME core OUTPUT_NAME soccerbiped)
target_compile_features(soccerbiped_core PUBLIC cxx_std_17)
target_include_directories(soccerbiped_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(soccerbiped_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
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
