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
  unit/test_kinematics.cpp
  unit/test_leg_ik.cpp
  unit/test_pd_servo.cpp
  unit/test_registry.cpp
  unit/test_run_plot.cpp
  unit/test_statistics.cpp)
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
  sb_cli_test("walk: unknown backend" ${_w} 2 "unknown backend \\(built: " --backend physx)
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
  sb_cli_test("walk: unwritable svg" ${_w} 2 "--svg: /no/such/dir/p.svg: cannot open file for writing"
    --svg /no/such/dir/p.svg --duration 0.1)
  sb_cli_test("walk: a short walk succeeds" ${_w} 0 "success" --duration 1)

  set(_e soccerbiped-eval)
  set(_wp run --family walk-push --trials 2)
  sb_cli_test("eval: unknown family" ${_e} 2 "unknown family 'dribbel' \\(known: walk-push, push-bisect\\)"
    run --family dribbel --trials 2)
  sb_cli_test("eval: zero trials" ${_e} 2 "--trials: must be > 0, got 0" run --family walk-push --trials 0)
  sb_cli_test("eval: negative trials" ${_e} 2 "--trials: must be > 0, got -3" run --family walk-push --trials -3)
  sb_cli_test("eval: too many trials" ${_e} 2 "--trials: must be <= 1000000" run --family walk-push --trials 2000000)
  sb_cli_test("eval: unreadable ranges file" ${_e} 2 "/no/such/ranges.json: cannot open file for reading"
    ${_wp} --ranges /no/such/ranges.json)
  sb_cli_test("eval: invalid ranges file" ${_e} 2 "bad_ranges.json: /walk-push/force: lower 700 > upper 100"
    ${_wp} --ranges ${CMAKE_CURRENT_SOURCE_DIR}/eval/bad_ranges.json)
  sb_cli_test("eval: shard index out of range" ${_e} 2 "--shard: 2/2: need 0 <= i < n" ${_wp} --shard 2/2)
  sb_cli_test("eval: malformed shard" ${_e} 2 "--shard: half: expected i/n" ${_wp} --shard half)
  sb_cli_test("eval: unknown backend" ${_e} 2 "--backend: physx: unknown backend \\(built: " ${_wp} --backend physx)
  sb_cli_test("eval: zero jobs" ${_e} 2 "--jobs: must be > 0, got 0" ${_wp} --jobs 0)
  sb_cli_test("eval: duration before the push" ${_e} 2 "--duration: 5 s ends before the latest push" ${_wp} --duration 5)
  sb_cli_test("eval: unwritable output" ${_e} 2 "--out: /no/such/dir/o.jsonl: cannot open file for writing"
    ${_wp} --out /no/such/dir/o.jsonl)
  sb_cli_test("eval: no subcommand" ${_e} 2 "A subcommand is required")
  sb_cli_test("eval: merge of a missing file" ${_e} 2 "/no/such/a.jsonl: cannot open file for reading"
    merge /no/such/a.jsonl)
  sb_cli_test("eval: merge of a file that is not trial records" ${_e} 2 "bad_ranges.json:1: not valid JSON"
    merge ${CMAKE_CURRENT_SOURCE_DIR}/eval/bad_ranges.json)

  # ---- the evaluation tool: its parts, determinism, shards -----------------
  add_executable(soccerbiped_eval_tests eval/test_eval.cpp)
  target_link_libraries(soccerbiped_eval_tests PRIVATE soccerbiped_test_main soccerbiped_eval
    soccerbiped_builtin_backends)
  catch_discover_tests(soccerbiped_eval_tests TEST_PREFIX "eval: " PROPERTIES LABELS eval)
  foreach(_check determinism shards)
    add_test(NAME "eval: ${_check} of walk-push runs" COMMAND ${CMAKE_COMMAND}
      -DPROGRAM=$<TARGET_FILE:soccerbiped-eval> -DRANGES=${CMAKE_CURRENT_SOURCE_DIR}/eval/short_ranges.json
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/eval/${_check}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/eval/eval_${_check}.cmake)
    set_tests_properties("eval: ${_check} of walk-push runs" PROPERTIES LABELS eval)
  endforeach()
endif()
add_subdirectory(benchmarks)
