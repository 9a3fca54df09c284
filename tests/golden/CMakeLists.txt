# Golden reports (ctest -L golden): fixed scenarios on every built engine,
# each report compared field by field with a committed one. A behaviour change
# regenerates them on purpose (regenerate.sh) in a commit of its own.
add_executable(soccerbiped_golden_compare compare_reports.cpp)
target_link_libraries(soccerbiped_golden_compare PRIVATE nlohmann_json::nlohmann_json)

file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.txt _sb_golden_lines)
foreach(_line IN LISTS _sb_golden_lines)
  if(_line MATCHES "^[ \t]*(#|$)")
    continue()
  endif()
  string(REGEX REPLACE "[ \t]+" ";" _fields "${_line}")
  list(POP_FRONT _fields _name _program)
  string(REPLACE ";" "|" _args "${_fields}")
  foreach(_backend IN LISTS SOCCERBIPED_BUILT_ENGINES)
    set(_test "golden: ${_backend}: ${_name}")
    add_test(NAME "${_test}" COMMAND ${CMAKE_COMMAND}
      -DPROGRAM=$<TARGET_FILE:soccerbiped-${_program}> "-DARGS=${_args}" -DBACKEND=${_backend}
      -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/reports/${_backend}/${_name}.json
      -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/${_backend}-${_name}.json
      -DCOMPARE=$<TARGET_FILE:soccerbiped_golden_compare> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake)
    set_tests_properties("${_test}" PROPERTIES LABELS golden)
  endforeach()
endforeach()
