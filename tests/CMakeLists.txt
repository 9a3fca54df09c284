find_package(Catch2 2 REQUIRED)
include(Catch)

# Shared test helpers: the catch2 main and the list of built backends.
add_library(soccerbiped_test_main STATIC support/catch_main.cpp)
target_link_libraries(soccerbiped_test_main PUBLIC Catch2::Catch2)

# ---- unit tests: the core only, no engine -------------------------------
add_executable(soccerbiped_unit_tests
  unit/test_ball.cpp
  unit/test_character_loader.cpp
  unit/test_curve_and_stable_pd.cpp
  unit/test_fel.cpp
  unit/test_json_text.cpp
  unit/test_footstep_def.cpp
  unit/test_footstep_dribble.cpp
  unit/test_footstep_kick.cpp
  unit/test_fall_detector.cpp
  unit/test_kinematics.cpp
  unit/test_leg_ik.cpp
  unit/test_pd_servo.cpp
  unit/test_penalty_contact.cpp
  unit/test_penalty_ground.cpp
  unit/test_registry.cpp
  unit/test_run_plot.cpp
  unit/test_soccer.cpp
  unit/test_statistics.cpp
  unit/test_step_timing.cpp
  unit/test_walk_stages.cpp
  support/state_builder.cpp)
target_link_libraries(soccerbiped_unit_tests PRIVATE soccerbiped_test_main SoccerBiped::core soccerbiped_program_support
  nlohmann_json::nlohmann_json)
target_include_directories(soccerbiped_unit_tests PRIVATE support)
target_compile_definitions(soccerbiped_unit_tests PRIVATE
  SOCCERBIPED_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/libsoccerbiped/data")
catch_discover_tests(soccerbiped_unit_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "unit: " PROPERTIES LABELS unit)

# ---- layers: no include crosses the core's layers the wrong way -----------
add_test(NAME "layers: no include crosses a layer the wrong way"
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)
# The check itself, on a fixture tree with one wrong include of each kind.
add_test(NAME "layers: the check names an upward include, an engine header in the core or an example, and a backend reading control"
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=${CMAKE_COMMAND}
    "-DARGS=-DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layers/fixture|-P|${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake"
    -DSTATUS=1 "-DPATTERN=model/upward.hpp: includes.*model may include only model.*engine.cpp: includes ode/ode.h: the core never.*engine.cpp: includes sim/scenario.hpp: control.*toy_world.cpp: includes.*backend may include only model,.*engine_in_example.cpp: includes mujoco/mujoco.h: engine headers"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
set_tests_properties("layers: no include crosses a layer the wrong way"
  "layers: the check names an upward include, an engine header in the core or an example, and a backend reading control"
  PROPERTIES LABELS layers)

# ---- style: no function in the core longer than 80 lines -------------------
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  file(GLOB_RECURSE _sb_core_sources ${PROJECT_SOURCE_DIR}/libsoccerbiped/src/*.cpp
    ${PROJECT_SOURCE_DIR}/libsoccerbiped/src/*.hpp ${PROJECT_SOURCE_DIR}/libsoccerbiped/include/*.hpp)
  add_test(NAME "style: no function in libsoccerbiped is longer than 80 lines"
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/style/function_length.py 80 ${_sb_core_sources})
  add_test(NAME "style: the length check names a function of 82 lines"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${Python3_EXECUTABLE}
      "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/style/function_length.py|80|${CMAKE_CURRENT_SOURCE_DIR}/style/fixture_long_function.cpp"
      -DSTATUS=1 "-DPATTERN=fixture_long_function.cpp:2: a function of 82 lines \\(at most 80\\)" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
  set_tests_properties("style: no function in libsoccerbiped is longer than 80 lines"
    "style: the length check names a function of 82 lines" PROPERTIES LABELS layers)
endif()

# ---- backend contract suite: the same tests on every built backend -------
# (The small test models and the ball drop are the contract kit's; shared here.)
add_library(soccerbiped_test_support STATIC support/test_backends.cpp support/footstep_misses.cpp)
target_include_directories(soccerbiped_test_support PUBLIC support ${PROJECT_SOURCE_DIR}/contract/src/support)
target_link_libraries(soccerbiped_test_support PUBLIC soccerbiped_builtin_backends SoccerBiped::contract)

# The installed kit (contract/) run on every built backend.
add_executable(soccerbiped_contract_tests contract/main.cpp)
target_link_libraries(soccerbiped_contract_tests PRIVATE soccerbiped_test_support)
catch_discover_tests(soccerbiped_contract_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "contract: " PROPERTIES LABELS contract
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp")

# ---- scenario tests: the real controllers for seconds to minutes -----------
add_executable(soccerbiped_scenario_tests scenario/test_walk_scenarios.cpp scenario/test_footstep_walk_scenarios.cpp
               scenario/test_soccer_scenarios.cpp scenario/test_penalty_contact_scenarios.cpp)
target_link_libraries(soccerbiped_scenario_tests PRIVATE soccerbiped_test_main soccerbiped_test_support)
target_compile_definitions(soccerbiped_scenario_tests PRIVATE
  SOCCERBIPED_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/libsoccerbiped/data")
catch_discover_tests(soccerbiped_scenario_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "scenario: " PROPERTIES LABELS scenario)

# ---- configure: an engine asked for but missing is an error naming its package
if(SOCCERBIPED_WITH_MUJOCO)
  add_test(NAME "configure: MuJoCo asked for but not found names the Debian package"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${CMAKE_COMMAND}
      "-DARGS=-S|${PROJECT_SOURCE_DIR}|-B|${CMAKE_CURRENT_BINARY_DIR}/configure-no-mujoco|-DCMAKE_IGNORE_PATH=/usr/include|-DSOCCERBIPED_WITH_ODE=OFF|-DSOCCERBIPED_WITH_BULLET=OFF|-DSOCCERBIPED_BUILD_TESTS=OFF|-DSOCCERBIPED_BUILD_EXAMPLES=OFF|-DSOCCERBIPED_BUILD_VIEWER=OFF"
      -DSTATUS=1 "-DPATTERN=MuJoCo .*not found.*'libmujoco-dev'.*SOCCERBIPED_WITH_MUJOCO=OFF"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
  set_tests_properties("configure: MuJoCo asked for but not found names the Debian package" PROPERTIES LABELS package)
endif()

# ---- the installed package, used from an out-of-tree consumer -------------
if(SOCCERBIPED_PACKAGE_TEST)
  string(REPLACE ";" "," _sb_components "${SOCCERBIPED_BUILT_COMPONENTS}")
  add_test(NAME "package: install and build an out-of-tree consumer"
    COMMAND ${CMAKE_COMMAND}
      -DSB_BUILD_DIR=${PROJECT_BINARY_DIR}
      -DSB_CONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
      -DSB_KIT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/contract_kit
      -DSB_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package
      -DSB_COMPONENTS=${_sb_components}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer_test.cmake)
  set_tests_properties("package: install and build an out-of-tree consumer" PROPERTIES LABELS package)
endif()

# ---- example programs: bad input exits 2 with a message saying what -------
if(SOCCERBIPED_BUILD_EXAMPLES)
  function(sb_cli_test name program status pattern)
    string(REPLACE ";" "|" _args "${ARGN}")
    add_test(NAME "cli: ${name}" COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}>
      "-DARGS=${_args}" -DSTATUS=${status} "-DPATTERN=${pattern}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
    set_tests_properties("cli: ${name}" PROPERTIES LABELS cli)
  endfunction()
  set(_w soccerbiped-walk)
  sb_cli_test("walk: NaN speed" ${_w} 2 "--speed: must be a finite number" --speed nan --duration 1)
  sb_cli_test("walk: negative duration" ${_w} 2 "--duration: must be > 0" --duration -3)
  sb_cli_test("walk: zero dt" ${_w} 2 "--dt: must be > 0" --dt 0)
  sb_cli_test("walk: unknown solver" ${_w} 2 "--solver: pgs: unknown solver" --solver pgs --duration 1)
  sb_cli_test("walk: a duration no run needs" ${_w} 2 "--duration: must be <= 1000000 s, got 1e\\+308" --duration 1e308)
  sb_cli_test("walk: a number past double's range in a character file" ${_w} 2
    "character--number-overflow-terminate.json: number out of range"
    --character ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/character--number-overflow-terminate.json)
  sb_cli_test("walk: a report that cannot be written (full disk)" ${_w} 2
    "--report: /dev/full: could not write the report" --duration 0.2 --report /dev/full)
  sb_cli_test("walk: a trace that cannot be written (full disk)" ${_w} 2
    "--trace: /dev/full: could not write the trace" --duration 0.2 --trace /dev/full)
  sb_cli_test("walk: a directory for a character file" ${_w} 2 "is a directory, not a file"
    --character ${CMAKE_CURRENT_SOURCE_DIR})
  # Accepted by the loader, these once ended in an ODE assertion (exit 3): a
  # norm that overflowed to inf. Upside down, the first falls; the second walks.
  sb_cli_test("walk: a root orientation with a 1e308 component is a direction" ${_w} 1 "fell at"
    --duration 0.3 --character ${CMAKE_CURRENT_SOURCE_DIR}/cli/character_quaternion_1e308.json)
  sb_cli_test("walk: a joint axis with a 1e308 component is a direction" ${_w} 0 "success"
    --duration 0.3 --character ${CMAKE_CURRENT_SOURCE_DIR}/cli/character_axis_1e308.json)
  sb_cli_test("walk: a key twice in a controller file" ${_w} 2
    "walk_duplicate_key.json: /schema: duplicate key 'schema'" --controller ${CMAKE_CURRENT_SOURCE_DIR}/cli/walk_duplicate_key.json)
  sb_cli_test("walk: dt too fine to finish" ${_w} 2 "--dt: 1e-09 s is finer than any use needs" --dt 1e-9)
  sb_cli_test("walk: unknown backend" ${_w} 2 "unknown backend \\(built: " --backend physx)
  sb_cli_test("walk: unknown contact model" ${_w} 2 "--contact: springs: unknown contact model \\(expected engine or penalty\\)"
    --contact springs)
  sb_cli_test("walk: a negative penalty stiffness names file, path and value" ${_w} 2
    "penalty_negative_stiffness.json: /penalty_contact/k_normal: must be > 0, got -100000"
    --contact penalty --character ${CMAKE_CURRENT_SOURCE_DIR}/cli/penalty_negative_stiffness.json)
  sb_cli_test("walk: a contact point outside its body names file, path and value" ${_w} 2
    "penalty_point_outside.json: /bodies/0/contact_points/1: contact point \\(0.3, 0, -0.02\\) lies outside every shape of body 'sole'"
    --contact penalty --character ${CMAKE_CURRENT_SOURCE_DIR}/cli/penalty_point_outside.json)
  sb_cli_test("walk: --contact penalty on a character without contact points" ${_w} 2
    "--contact: penalty: character 'biped90-no-points' has no contact points"
    --contact penalty --duration 0.1 --character ${CMAKE_CURRENT_SOURCE_DIR}/cli/character_no_contact_points.json)
  sb_cli_test("walk: malformed push" ${_w} 2 "--push: 10,abc: 'abc' is not a number" --push 10,abc)
  sb_cli_test("walk: push with too few numbers" ${_w} 2 "expected 5 comma-separated numbers, got 3" --push 1,2,3)
  sb_cli_test("walk: push of zero duration" ${_w} 2 "duration must be > 0" --push 1,100,0,0,0)
  sb_cli_test("walk: unknown option" ${_w} 2 "--bogus" --bogus 1)
  sb_cli_test("walk: missing controller file" ${_w} 2 "/no/such/walk.json: cannot open file" --controller /no/such/walk.json)
  sb_cli_test("walk: invalid controller file" ${_w} 2 "bad_walk.json: /states/0/duration: must be > 0, got -0.5"
    --controller ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_walk.json)
  sb_cli_test("walk: unwritable report" ${_w} 2 "--report: /no/such/dir/r.json: cannot open file for writing"
    --report /no/such/dir/r.json --duration 0.1)
  sb_cli_test("walk: malformed sideways command" ${_w} 2 "--sideways-at: 3: expected 2 comma-separated numbers" --sideways-at 3)
  sb_cli_test("walk: sideways faster than a walk" ${_w} 2 "--sideways-at: 2,5: speed must be in \\[-1, 1\\] m/s" --sideways-at 2,5)
  sb_cli_test("walk: a heading in degrees" ${_w} 2 "--heading: 90: heading must be within ±12.57 rad \\(radians, not degrees\\)" --heading 90)
  sb_cli_test("walk: a turn in degrees" ${_w} 2 "--turn: 1,-180: heading must be within ±12.57 rad" --turn 1,-180)
  sb_cli_test("walk: absurd gain scale" ${_w} 2 "--gain-scale: must be <= 100, got 1000000000" --gain-scale 1e9)
  sb_cli_test("walk: speed change to a run" ${_w} 2 "--speed-at: 5,9: speed must be in \\[0, 3\\] m/s" --speed-at 5,9)
  sb_cli_test("walk: a push that blows the physics up" ${_w} 2 "simulation: t = 1.0005 s: the physics blew up: pelvis moves at"
    --push 1,1e15,0,0,0.2 --duration 2)
  sb_cli_test("walk: turn before the start" ${_w} 2 "--turn: -5,1: time must be >= 0" --turn -5,1)
  sb_cli_test("walk: footsteps before the start" ${_w} 2 "--footsteps-from: must be >= 0, got -3" --footsteps-from -3)
  sb_cli_test("walk: a footstep no leg can take" ${_w} 2 "--footstep: 2,0.2: unreachable: X must be in \\[-0.3, 0.8\\]" --footstep 2,0.2)
  sb_cli_test("walk: a footstep crossing the stance foot" ${_w} 2 "--footstep: 0.3,-0.1: unreachable: .*would cross the stance foot"
    --balance capture-point --footstep 0.3,-0.1)
  sb_cli_test("walk: a footstep turning too far" ${_w} 2 "--footstep: 0.3,0.2,2: TURN must be within ±0.8 rad per step"
    --balance capture-point --footstep 0.3,0.2,2)
  sb_cli_test("walk: unwritable svg" ${_w} 2 "--svg: /no/such/dir/p.svg: cannot open file for writing"
    --svg /no/such/dir/p.svg --duration 0.1)
  sb_cli_test("walk: a short walk succeeds" ${_w} 0 "success" --duration 1)
  set(_k soccerbiped-kick)
  set(_d soccerbiped-dribble)
  sb_cli_test("kick: ball inside the biped" ${_k} 2 "--ball: the ball at \\(0.1, 0\\) is inside the biped" --ball 0.1,0)
  sb_cli_test("kick: ball inside the goal" ${_k} 2 "--ball: the ball at \\(5, 0\\) is inside or on the goal mouth"
    --ball 5,0 --goal 5.05,0)
  sb_cli_test("kick: goal of zero width" ${_k} 2 "--goal-width: must be > 0, got 0" --goal-width 0)
  sb_cli_test("kick: NaN ball coordinates" ${_k} 2 "--ball: nan,0: .nan. is not a finite number" --ball nan,0)
  sb_cli_test("kick: distance without a target" ${_k} 2 "--distance: needs --target" --distance 10)
  sb_cli_test("kick: ball with three numbers" ${_k} 2 "--ball: 1,2,3: expected X,Y or X,Y,VX,VY, got 3 numbers" --ball 1,2,3)
  sb_cli_test("kick: invalid skill file" ${_k} 2 "bad_kick.json: /kick/window: lower 0.5 >= upper 0.1"
    --controller ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_kick.json)
  sb_cli_test("dribble: misspelt field in the skill file" ${_d} 2
    "misspelt_dribble.json: /dribble/tap_strenght: unknown field 'tap_strenght'"
    --controller ${CMAKE_CURRENT_SOURCE_DIR}/cli/misspelt_dribble.json)
  sb_cli_test("dribble: the footstep dribble on the SIMBICON walk is refused" ${_d} 2
    "dribble_footstep.json: /footstep_dribble/enabled: the footstep dribble needs the footstep walk \\(--balance capture-point\\)"
    --controller ${PROJECT_SOURCE_DIR}/libsoccerbiped/data/controllers/dribble_footstep.json)
  sb_cli_test("kick: the kick on placed feet on the SIMBICON walk is refused" ${_k} 2
    "kick_footstep.json: /footstep_kick/enabled: the kick on placed feet needs the footstep walk \\(--balance capture-point\\)"
    --controller ${PROJECT_SOURCE_DIR}/libsoccerbiped/data/controllers/kick_footstep.json)
  sb_cli_test("dribble: ball off any field" ${_d} 2 "--ball: .* m is off any field \\(at most 1000 m" --ball 1e308,0)
  sb_cli_test("kick: goal off any field" ${_k} 2 "--goal: .* m is off any field" --goal 5000,0)
  sb_cli_test("dribble: NaN goal" ${_d} 2 "--goal: " --goal 20,nan)
  sb_cli_test("dribble: ball inside the biped" ${_d} 2 "is inside the biped" --ball 0,0.2)
  sb_cli_test("dribble: bad --fel value" ${_d} 2 "--fel: maybe: expected on or off" --fel maybe)
  sb_cli_test("kick: zero gain scale" ${_k} 2 "--gain-scale: must be > 0" --gain-scale 0)
  sb_cli_test("dribble: tables without learning" ${_d} 2 "--fel-load: .*feedback error learning is off"
    --fel off --fel-load ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_walk.json)
  set(_e soccerbiped-eval)
  set(_wp run --family walk-push --trials 2)
  sb_cli_test("eval: unknown family" ${_e} 2 "unknown family 'dribbel' \\(known: walk-push, push-bisect, walk-speed, footsteps, footsteps-width, footsteps-turn, footsteps-fresh, footsteps-manoeuvre, footsteps-manoeuvre-hard, footsteps-aside, kick, kick-long, kick-aim, kick-distance, dribble, moving-ball\\)"
    run --family dribbel --trials 2)
  sb_cli_test("eval: unknown contact model" ${_e} 2 "--contact: springs: unknown contact model"
    run --family kick --trials 1 --contact springs)
  sb_cli_test("eval: zero trials" ${_e} 2 "--trials: must be > 0, got 0" run --family walk-push --trials 0)
  sb_cli_test("eval: negative trials" ${_e} 2 "--trials: must be > 0, got -3" run --family walk-push --trials -3)
  sb_cli_test("eval: too many trials" ${_e} 2 "--trials: must be <= 1000000" run --family walk-push --trials 2000000)
  sb_cli_test("eval: unreadable ranges file" ${_e} 2 "/no/such/ranges.json: cannot open file for reading"
    ${_wp} --ranges /no/such/ranges.json)
  sb_cli_test("eval: invalid ranges file" ${_e} 2 "bad_ranges.json: /walk-push/force: lower 700 > upper 100"
    ${_wp} --ranges ${CMAKE_CURRENT_SOURCE_DIR}/eval/bad_ranges.json)
  sb_cli_test("eval: shard index out of range" ${_e} 2 "--shard: 2/2: need 0 <= i < n" ${_wp} --shard 2/2)
  sb_cli_test("eval: malformed shard" ${_e} 2 "--shard: half: expected i/n" ${_wp} --shard half)
  sb_cli_test("eval: unknown backend" ${_e} 2 "--backend: physx: unknown backend 'physx' \\(built: " ${_wp} --backend physx)
  sb_cli_test("eval: unknown backend in a list" ${_e} 2 "--backend: ode,physx: unknown backend 'physx'" ${_wp} --backend ode,physx)
  sb_cli_test("eval: unknown solver" ${_e} 2 "--solver: lcp: unknown solver \\(expected exact or iterative\\)" ${_wp} --solver lcp)
  sb_cli_test("eval: negative solver iterations" ${_e} 2 "--solver-iterations: must be in \\[1, 10000\\]" ${_wp} --solver-iterations -1)
  sb_cli_test("eval: a skill for a walk family" ${_e} 2 "--skill: k.json: the walk-push family runs no skill" ${_wp} --skill k.json)
  sb_cli_test("eval: a zero gain scale" ${_e} 2 "--gain-scale: must be in \\(0, 100\\], got 0" ${_wp} --gain-scale 0)
  sb_cli_test("eval: learning neither on nor off" ${_e} 2 "--fel: yes: expected on or off" ${_wp} --fel yes)
  sb_cli_test("eval: a step too coarse" ${_e} 2 "--dt: must be in \\[1e-05, 0.01\\] s, got 0.5" ${_wp} --dt 0.5)
  sb_cli_test("eval: unreadable walk controller" ${_e} 2 "--walk-controller: /no/such/walk.json: cannot open file for reading"
    ${_wp} --walk-controller /no/such/walk.json)
  sb_cli_test("eval: unknown launcher" ${_e} 2 "--launcher: pbs: unknown launcher" ${_wp} --launcher pbs)
  sb_cli_test("eval: a shard with the slurm launcher" ${_e} 2 "--shard: 0/2: is chosen by --launcher slurm" ${_wp} --shard 0/2 --launcher slurm)
  sb_cli_test("eval: zero jobs" ${_e} 2 "--jobs: must be > 0, got 0" ${_wp} --jobs 0)
  sb_cli_test("eval: duration before the push" ${_e} 2 "--duration: 5 s ends before the latest push" ${_wp} --duration 5)
  sb_cli_test("eval: unwritable output" ${_e} 2 "--out: /no/such/dir/o.jsonl: cannot open file for writing"
    ${_wp} --out /no/such/dir/o.jsonl)
  sb_cli_test("eval: no subcommand" ${_e} 2 "A subcommand is required")
  sb_cli_test("eval: merge of a missing file" ${_e} 2 "/no/such/a.jsonl: cannot open file for reading"
    merge /no/such/a.jsonl)
  sb_cli_test("eval: merge of a file that is not trial records" ${_e} 2 "bad_ranges.json:1: malformed JSON at byte"
    merge ${CMAKE_CURRENT_SOURCE_DIR}/eval/bad_ranges.json)

  # The programs' exception-to-exit-status mapping.
  add_executable(soccerbiped_program_tests cli/test_guarded_main.cpp)
  target_link_libraries(soccerbiped_program_tests PRIVATE soccerbiped_test_main soccerbiped_example_common)
  catch_discover_tests(soccerbiped_program_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "cli: " PROPERTIES LABELS cli)

  # ---- the evaluation tool: its parts, determinism, shards -----------------
  add_executable(soccerbiped_eval_tests eval/test_eval.cpp)
  target_link_libraries(soccerbiped_eval_tests PRIVATE soccerbiped_test_main soccerbiped_eval
    soccerbiped_builtin_backends)
  target_compile_definitions(soccerbiped_eval_tests PRIVATE
    SOCCERBIPED_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/libsoccerbiped/data")
  catch_discover_tests(soccerbiped_eval_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "eval: " PROPERTIES LABELS eval)
  # The footstep dribble's issue bars on fixed subsets of the eval families
  # (80 dribbles, ~4 min on 2 cores): label slow, left out of the CI run.
  add_test(NAME "eval: the footstep dribble's bars on the first 20 dribble and moving-ball starts"
    COMMAND soccerbiped_eval_tests "[slow]")
  set_tests_properties("eval: the footstep dribble's bars on the first 20 dribble and moving-ball starts"
    PROPERTIES LABELS "eval;slow")
  foreach(_check determinism shards)
    add_test(NAME "eval: ${_check} of walk-push runs" COMMAND ${CMAKE_COMMAND}
      -DPROGRAM=$<TARGET_FILE:soccerbiped-eval> -DRANGES=${CMAKE_CURRENT_SOURCE_DIR}/eval/short_ranges.json
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/eval/${_check}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/eval/eval_${_check}.cmake)
    set_tests_properties("eval: ${_check} of walk-push runs" PROPERTIES LABELS eval)
  endforeach()
  if(TARGET soccerbiped-kick)
    add_test(NAME "eval: a kick trial's replay command repeats it" COMMAND ${CMAKE_COMMAND}
      -DPROGRAM=$<TARGET_FILE:soccerbiped-eval> -DKICK=$<TARGET_FILE:soccerbiped-kick>
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/eval/replay -P ${CMAKE_CURRENT_SOURCE_DIR}/eval/eval_replay.cmake)
    set_tests_properties("eval: a kick trial's replay command repeats it" PROPERTIES LABELS eval)
    add_test(NAME "eval: a low-gain, learning kick trial's replay command repeats its gains and learning"
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:soccerbiped-eval> -DKICK=$<TARGET_FILE:soccerbiped-kick>
      "-DEXTRA=--gain-scale 0.8 --fel on" -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/eval/replay_gains
      -P ${CMAKE_CURRENT_SOURCE_DIR}/eval/eval_replay.cmake)
    set_tests_properties("eval: a low-gain, learning kick trial's replay command repeats its gains and learning"
      PROPERTIES LABELS eval)
  endif()
endif()

# ---- the optimiser: its parts, bad input, resume, determinism ---------------
if(TARGET soccerbiped-optimize)
  add_executable(soccerbiped_optimize_tests optimize/test_optimize.cpp)
  target_link_libraries(soccerbiped_optimize_tests PRIVATE soccerbiped_test_main soccerbiped_optimize)
  catch_discover_tests(soccerbiped_optimize_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "optimize: " PROPERTIES LABELS optimize)
  set(_o soccerbiped-optimize)
  set(_od ${CMAKE_CURRENT_SOURCE_DIR}/optimize)
  sb_cli_test("optimize: a parameter that does not exist" ${_o} 2
    "bad_pointer.json: /parameters/0/pointer: /kick/distance_gain does not exist in the skill file"
    run ${_od}/bad_pointer.json --out ${CMAKE_CURRENT_BINARY_DIR}/optimize/bad)
  sb_cli_test("optimize: bounds reversed" ${_o} 2
    "bad_bounds.json: /parameters/0: bounds reversed or empty: lower 2.5 >= upper 0.5"
    run ${_od}/bad_bounds.json --out ${CMAKE_CURRENT_BINARY_DIR}/optimize/bad)
  sb_cli_test("optimize: an empty budget" ${_o} 2
    "bad_budget.json: /budget/generations: expected a whole number in \\[1, 100000\\], got 0"
    run ${_od}/bad_budget.json --out ${CMAKE_CURRENT_BINARY_DIR}/optimize/bad)
  sb_cli_test("optimize: a missing study" ${_o} 2 "/no/such/study.json: cannot open file for reading"
    run /no/such/study.json --out ${CMAKE_CURRENT_BINARY_DIR}/optimize/bad)
  sb_cli_test("optimize: unknown launcher" ${_o} 2 "--launcher: pbs: unknown launcher"
    run ${_od}/tiny_kick_distance.json --out ${CMAKE_CURRENT_BINARY_DIR}/optimize/bad --launcher pbs)
  sb_cli_test("optimize: validate without held-out seeds" ${_o} 2
    "no_held_out.json: /held_out: missing: validate needs held-out seeds"
    validate ${_od}/no_held_out.json --candidate ${CMAKE_CURRENT_BINARY_DIR}/optimize/bad)
  sb_cli_test("optimize: validate on a seed the search saw" ${_o} 2
    "--seeds: seed 5 is searched or re-evaluated on by .*tiny_kick_distance.json: held-out seeds must be others"
    validate ${_od}/tiny_kick_distance.json --candidate ${CMAKE_CURRENT_BINARY_DIR}/optimize/bad --seeds 900,5)
  # No sbatch on PATH: the launcher says so before anything runs.
  add_test(NAME "cli: optimize: slurm without sbatch" COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=${CMAKE_COMMAND} "-DARGS=-E|env|PATH=/nonexistent|$<TARGET_FILE:soccerbiped-optimize>|run|${_od}/tiny_kick_distance.json|--out|${CMAKE_CURRENT_BINARY_DIR}/optimize/bad|--launcher|slurm"
    -DSTATUS=2 "-DPATTERN=--launcher: slurm: sbatch not found on PATH" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
  add_test(NAME "cli: eval: slurm without sbatch" COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=${CMAKE_COMMAND} "-DARGS=-E|env|PATH=/nonexistent|$<TARGET_FILE:soccerbiped-eval>|run|--family|kick|--trials|2|--launcher|slurm"
    -DSTATUS=2 "-DPATTERN=--launcher: slurm: sbatch not found on PATH" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
  set_tests_properties("cli: optimize: slurm without sbatch" "cli: eval: slurm without sbatch" PROPERTIES LABELS cli)
  file(GLOB _studies ${PROJECT_SOURCE_DIR}/examples/optimize/studies/*.json)
  list(FILTER _studies EXCLUDE REGEX "-(walk|skill)\\.json$")  # a study's result, kept beside it (a next stage may start from it)
  foreach(_study IN LISTS _studies)
    get_filename_component(_name ${_study} NAME)
    sb_cli_test("optimize: the shipped study ${_name} reads" ${_o} 0 "" check ${_study})
  endforeach()
  add_test(NAME "optimize: an interrupted run resumes to the same history" COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=$<TARGET_FILE:soccerbiped-optimize> -DSTUDY=${_od}/tiny_kick_distance.json
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/optimize/resume -P ${_od}/optimize_resume.cmake)
  add_test(NAME "optimize: the best candidates re-evaluated on fresh seeds give the result" COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=$<TARGET_FILE:soccerbiped-optimize> -DSTUDY=${_od}/tiny_reevaluate.json
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/optimize/reevaluate -P ${_od}/optimize_reevaluate.cmake)
  set_tests_properties("optimize: an interrupted run resumes to the same history"
    "optimize: the best candidates re-evaluated on fresh seeds give the result" PROPERTIES LABELS optimize)
endif()

# ---- Slurm: the launchers against the real scheduler, on a local cluster -----
# A one-node cluster (examples/eval/slurm/local-cluster.sh, needs root and
# Debian's slurmctld slurmd slurm-client munge) started once for these tests.
option(SOCCERBIPED_SLURM_TESTS "run the Slurm launcher tests on a local cluster (needs root)" ON)
if(SOCCERBIPED_SLURM_TESTS AND TARGET soccerbiped-optimize)
  set(_cluster ${PROJECT_SOURCE_DIR}/examples/eval/slurm/local-cluster.sh)
  set(_slurm_dir ${CMAKE_CURRENT_BINARY_DIR}/slurm/cluster)
  add_test(NAME "slurm: start the local cluster" COMMAND bash ${_cluster} start ${_slurm_dir})
  add_test(NAME "slurm: stop the local cluster" COMMAND bash ${_cluster} stop ${_slurm_dir})
  set_tests_properties("slurm: start the local cluster" PROPERTIES FIXTURES_SETUP slurm LABELS slurm)
  set_tests_properties("slurm: stop the local cluster" PROPERTIES FIXTURES_CLEANUP slurm LABELS slurm)
  add_test(NAME "slurm: eval kick on every engine, records identical to local" COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=$<TARGET_FILE:soccerbiped-eval> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/slurm/eval
    -P ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_eval.cmake)
  add_test(NAME "slurm: a 2-generation optimisation, history identical to local" COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=$<TARGET_FILE:soccerbiped-optimize> -DSTUDY=${CMAKE_CURRENT_SOURCE_DIR}/optimize/tiny_kick_distance.json
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/slurm/optimize -P ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_optimize.cmake)
  set_tests_properties("slurm: eval kick on every engine, records identical to local"
    "slurm: a 2-generation optimisation, history identical to local" PROPERTIES
    FIXTURES_REQUIRED slurm LABELS slurm RESOURCE_LOCK slurm_cluster ENVIRONMENT "SLURM_CONF=${_slurm_dir}/slurm.conf")
endif()

# ---- the viewer: bad input (no display needed), then screenshots under Xvfb --
if(TARGET soccerbiped-view)
  set(_v soccerbiped-view)
  sb_cli_test("view: unreadable trace" ${_v} 2 "--replay: /no/such/trace.csv: cannot open file for reading"
    --replay /no/such/trace.csv)
  sb_cli_test("view: trace with a wrong header" ${_v} 2 "bad_trace.csv: line 1: no 'com_z' column: not a trace written by --trace"
    --replay ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_trace.csv)
  sb_cli_test("view: unwritable screenshot" ${_v} 2 "--screenshot: /no/such/dir/s.png: cannot open file for writing"
    --screenshot 1 /no/such/dir/s.png)
  # A directory inside a regular file cannot be made, not even by root.
  sb_cli_test("view: unwritable record directory" ${_v} 2 "--record: .*bad_walk.json/frames: cannot create directory"
    --record ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_walk.json/frames)
  sb_cli_test("view: screenshot after the run" ${_v} 2 "--screenshot: 30: after the end of the run" --screenshot 30 x.png)
  sb_cli_test("view: malformed camera" ${_v} 2 "--camera: 1,2,3: expected 6 comma-separated numbers" --camera 1,2,3)
  sb_cli_test("view: walk options on a kick" ${_v} 2 "--speed: only for --scenario walk" --scenario kick --speed 1)

  # The viewer's camera math and trace reader, no display needed.
  add_executable(soccerbiped_viewer_unit_tests viewer/test_view_files.cpp)
  target_link_libraries(soccerbiped_viewer_unit_tests PRIVATE soccerbiped_test_main soccerbiped_viewer_files)
  catch_discover_tests(soccerbiped_viewer_unit_tests EXTRA_ARGS --warn NoTests TEST_PREFIX "viewer: " PROPERTIES LABELS viewer)

  find_program(SB_XVFB_RUN xvfb-run)
  if(SB_XVFB_RUN)
    # A known state (the default walk at t = 1 s) from a fixed camera, three ways.
    set(_shots ${CMAKE_CURRENT_BINARY_DIR}/viewer)
    file(MAKE_DIRECTORY ${_shots})
    set(_cam 1.6,-3.4,1.3,0.6,0,0.75)
    set(_shot ${SB_XVFB_RUN} -a $<TARGET_FILE:${_v}> --camera ${_cam} --width 640 --height 480 --screenshot 1)
    add_test(NAME "viewer: screenshot of the walk at 1 s" COMMAND ${_shot} ${_shots}/walk_t1.png)
    add_test(NAME "viewer: screenshot without the ghost" COMMAND ${_shot} ${_shots}/walk_t1_no_ghost.png --ghost off)
    add_test(NAME "viewer: screenshot without force arrows" COMMAND ${_shot} ${_shots}/walk_t1_no_forces.png --forces off)
    foreach(_t "screenshot of the walk at 1 s" "screenshot without the ghost" "screenshot without force arrows")
      set_tests_properties("viewer: ${_t}" PROPERTIES LABELS viewer FIXTURES_SETUP viewer_shots RESOURCE_LOCK xvfb)
    endforeach()
    add_executable(soccerbiped_viewer_check viewer/check_screenshot.cpp)
    target_link_libraries(soccerbiped_viewer_check PRIVATE soccerbiped_viewer_files soccerbiped_example_common soccerbiped_builtin_backends)
    add_test(NAME "viewer: the biped's pixels fall in its projected box; ghost and forces change the image"
      COMMAND soccerbiped_viewer_check 1 ${_cam} ${_shots}/walk_t1.png ${_shots}/walk_t1_no_ghost.png
        ${_shots}/walk_t1_no_forces.png)
    set_tests_properties("viewer: the biped's pixels fall in its projected box; ghost and forces change the image"
      PROPERTIES LABELS viewer FIXTURES_REQUIRED viewer_shots)

    # Headless recording and the replay of a trace.
    add_test(NAME "viewer: record PNG frames and replay a trace" COMMAND ${CMAKE_COMMAND}
      -DVIEW=$<TARGET_FILE:${_v}> -DXVFB_RUN=${SB_XVFB_RUN} -DWORK=${_shots}/record
      -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/record_and_replay.cmake)
    set_tests_properties("viewer: record PNG frames and replay a trace" PROPERTIES LABELS viewer RESOURCE_LOCK xvfb)
  endif()

endif()
# ---- hostile values for every option of every program ---------------------
if(SOCCERBIPED_BUILD_EXAMPLES AND Python3_FOUND)
  set(_sb_programs walk=$<TARGET_FILE:soccerbiped-walk> kick=$<TARGET_FILE:soccerbiped-kick>
    dribble=$<TARGET_FILE:soccerbiped-dribble> eval=$<TARGET_FILE:soccerbiped-eval>)
  string(JOIN "," _sb_engines ${SOCCERBIPED_BUILT_ENGINES})
  set(_sb_display)
  if(TARGET soccerbiped-view)
    list(APPEND _sb_programs view=$<TARGET_FILE:soccerbiped-view>)
    find_program(SB_XVFB_RUN xvfb-run)
    if(SB_XVFB_RUN)
      set(_sb_display ${SB_XVFB_RUN} -a)  # one display for every run: the viewer renders what it accepts
    endif()
  endif()
  add_test(NAME "cli: hostile values for every option of every program end in exit 0, 1 or 2"
    COMMAND ${_sb_display} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/fuzz_options.py --seed 1 --values 8
      ${_sb_programs})
  add_test(NAME "cli: the data files the loader fuzzer accepts run on every engine without a crash"
    COMMAND ${_sb_display} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_accepted.py
      --harness $<TARGET_FILE:soccerbiped_fuzz_loaders> --seed 5 --per-target 10 --backends ${_sb_engines}
      ${_sb_programs})
  set_tests_properties("cli: the data files the loader fuzzer accepts run on every engine without a crash"
    PROPERTIES LABELS cli TIMEOUT 900)
  add_test(NAME "cli: the option fuzzer fails on a program that exits 3"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${Python3_EXECUTABLE}
      "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/cli/fuzz_options.py|--values|2|walk=${CMAKE_CURRENT_SOURCE_DIR}/cli/fixture_internal_error.sh"
      -DSTATUS=1 "-DPATTERN=FAIL .*--speed.* exit 3: fixture: internal error" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
  set_tests_properties("cli: hostile values for every option of every program end in exit 0, 1 or 2"
    "cli: the option fuzzer fails on a program that exits 3" PROPERTIES LABELS cli TIMEOUT 900)
endif()

if(SOCCERBIPED_BUILD_EXAMPLES)
  add_subdirectory(golden)
  add_subdirectory(fuzz)  # the eval's ranges and records are among the loaders
endif()
add_subdirectory(benchmarks)
