# The loader fuzz harness: mutated shipped files into every loader; each input
# must be accepted or refused with a DataError. run-tests.sh runs it again in
# the ASan + UBSan build, where a memory error or undefined behaviour fails too.
find_package(CLI11 REQUIRED)
add_executable(soccerbiped_fuzz_loaders fuzz_loaders.cpp json_mutator.cpp ../support/state_builder.cpp)
target_include_directories(soccerbiped_fuzz_loaders PRIVATE ../support)
target_link_libraries(soccerbiped_fuzz_loaders PRIVATE soccerbiped_eval SoccerBiped::core CLI11::CLI11
  nlohmann_json::nlohmann_json)
if(TARGET soccerbiped_viewer_files)  # the viewer's --replay trace reader, when the viewer is built
  target_link_libraries(soccerbiped_fuzz_loaders PRIVATE soccerbiped_viewer_files)
  target_include_directories(soccerbiped_fuzz_loaders PRIVATE ${PROJECT_SOURCE_DIR}/examples/viewer)
  target_compile_definitions(soccerbiped_fuzz_loaders PRIVATE SB_FUZZ_TRACE)
endif()

add_test(NAME "fuzz: 20000 mutated data files into every loader, each accepted or refused with a DataError"
  COMMAND soccerbiped_fuzz_loaders --inputs 20000 --seed 1 --corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus
    --save ${CMAKE_CURRENT_BINARY_DIR}/failures)
# The harness itself: a loader that throws something else is a failure.
add_test(NAME "fuzz: the harness fails on an exception that is not a DataError"
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:soccerbiped_fuzz_loaders> "-DARGS=--inputs|0|--inject-failure"
    -DSTATUS=1 "-DPATTERN=FAIL self-test input injected: not a DataError: injected failure"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/../cli/expect_exit.cmake)
set_tests_properties("fuzz: 20000 mutated data files into every loader, each accepted or refused with a DataError"
  "fuzz: the harness fails on an exception that is not a DataError" PROPERTIES LABELS fuzz TIMEOUT 600)
