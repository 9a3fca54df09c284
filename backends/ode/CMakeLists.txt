# SoccerBiped::ode — the adapter over ODE. ODE headers stay in src/.
soccerbiped_add_backend(ode src/ode_world.cpp)
