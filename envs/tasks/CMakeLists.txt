add_library(envs_tasks
  task.cpp registry.cpp parts.cpp
  metaworld/metaworld_task.cpp metaworld/drawer_close.cpp
  robosuite/robosuite_task.cpp robosuite/panda_lift.cpp
  kitchen/kitchen_task.cpp kitchen/micro_open.cpp)
target_link_libraries(envs_tasks PUBLIC envs_controllers envs_renderer)
