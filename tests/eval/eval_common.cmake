# Helpers for the eval tests: run the program, and read a JSON-lines file
# without its timing fields (wall_time, real_time_factor differ run to run).
function(eval_run out_prefix)
  execute_process(COMMAND ${PROGRAM} ${ARGN} --out ${out_prefix}.jsonl
    RESULT_VARIABLE rc OUTPUT_VARIABLE table ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "soccerbiped-eval ${ARGN} exited with ${rc}:\n${err}")
  endif()
  file(WRITE ${out_prefix}.md "${table}")
endfunction()

function(eval_untimed path out_var)
  file(READ ${path} text)
  string(REGEX REPLACE "\"(wall_time|real_time_factor)\":[-+0-9.eE]+,?" "" text "${text}")
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

function(eval_expect_equal a b what)
  if(NOT "${a}" STREQUAL "${b}")
    message(FATAL_ERROR "${what} differ")
  endif()
endfunction()
