# A user's own backend, checked with the installed contract kit and run by the
# installed programs, from outside the SoccerBiped tree. The backend is a
# decorator over ODE (my_backend.hpp).
cmake_minimum_required(VERSION 3.16)
project(soccerbiped_contract_kit_user LANGUAGES CXX)

find_package(SoccerBiped 0.1 CONFIG REQUIRED COMPONENTS ode contract programs)

add_executable(my_backend_contract main.cpp)
target_compile_features(my_backend_contract PRIVATE cxx_std_17)
target_link_libraries(my_backend_contract PRIVATE SoccerBiped::contract SoccerBiped::ode)

# The same backend in a user's own soccerbiped-walk.
add_executable(my_walk my_walk.cpp)
target_compile_features(my_walk PRIVATE cxx_std_17)
target_link_libraries(my_walk PRIVATE SoccerBiped::programs SoccerBiped::ode)
