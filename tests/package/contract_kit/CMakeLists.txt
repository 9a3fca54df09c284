# A user's own backend checked with the installed contract kit, from outside
# the SoccerBiped tree. The backend here is a decorator over ODE (what a user
# adapter over another engine would be, minus the engine).
cmake_minimum_required(VERSION 3.16)
project(soccerbiped_contract_kit_user LANGUAGES CXX)

find_package(SoccerBiped 0.1 CONFIG REQUIRED COMPONENTS ode contract)

add_executable(my_backend_contract main.cpp)
target_compile_features(my_backend_contract PRIVATE cxx_std_17)
target_link_libraries(my_backend_contract PRIVATE SoccerBiped::contract SoccerBiped::ode)
