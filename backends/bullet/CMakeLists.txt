# SoccerBiped::bullet — the adapter over Bullet. Bullet headers stay in src/.
soccerbiped_add_backend(bullet src/bullet_world.cpp)
