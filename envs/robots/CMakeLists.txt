add_library(envs_robots kinematic_chain.cpp robot_description.cpp robot.cpp)
target_link_libraries(envs_robots PUBLIC envs_physics PRIVATE yaml-cpp)
