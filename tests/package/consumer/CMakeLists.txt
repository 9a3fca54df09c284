# A program outside the SoccerBiped tree that uses the installed package,
# the way a user's simulator would.
cmake_minimum_required(VERSION 3.16)
project(soccerbiped_consumer LANGUAGES CXX)

set(SB_COMPONENTS "ode,bullet" CACHE STRING "Comma-separated components to ask for")
string(REPLACE "," ";" _components "${SB_COMPONENTS}")

find_package(SoccerBiped 0.1 CONFIG REQUIRED COMPONENTS ${_components})

add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_17)
target_link_libraries(consumer PRIVATE SoccerBiped::core)
foreach(_c IN LISTS _components)
  target_link_libraries(consumer PRIVATE SoccerBiped::${_c})
  string(TOUPPER "${_c}" _C)
  target_compile_definitions(consumer PRIVATE CONSUMER_HAS_${_C}=1)
endforeach()
target_compile_definitions(consumer PRIVATE CONSUMER_DATA_DIR="${SoccerBiped_DATA_DIR}")
