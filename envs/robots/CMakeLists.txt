add_library(envs_robots kinematic_chain.cpp robot.cpp)
target_link_libraries(envs_robots PUBLIC envs_physics)
