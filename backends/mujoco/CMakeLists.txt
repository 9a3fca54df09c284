# SoccerBiped::mujoco — the adapter over MuJoCo. MuJoCo headers stay in src/.
soccerbiped_add_backend(mujoco src/mujoco_world.cpp)
