# Helpers for the example programs and their tests, not part of the core:
# command-line value parsing, the top-down SVG plot of a run, statistics.
add_library(soccerbiped_program_support STATIC
  soccerbiped_programs/balance_choice.cpp
  soccerbiped_programs/cli_values.cpp
  soccerbiped_programs/run_plot.cpp
  soccerbiped_programs/statistics.cpp)
target_include_directories(soccerbiped_program_support PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(soccerbiped_program_support PUBLIC SoccerBiped::core PRIVATE fmt::fmt)
target_compile_options(soccerbiped_program_support PRIVATE -Wall -Wextra -Wpedantic)
