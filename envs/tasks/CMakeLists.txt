# The shared task vocabulary, the suites' bases and every task file. A task registers itself from
# its own .cpp (registry.h), so a new task file under a suite folder is picked up by the glob and
# needs no edit here.
file(GLOB MB_TASK_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/metaworld/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/robosuite/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kitchen/*.cpp)
add_library(envs_tasks_archive STATIC task.cpp task_robots.cpp registry.cpp parts.cpp ${MB_TASK_SOURCES})
target_link_libraries(envs_tasks_archive PUBLIC envs_controllers envs_renderer)

# Registrations are static objects nothing else references: link the whole archive so the linker
# keeps them.
add_library(envs_tasks INTERFACE)
target_link_libraries(envs_tasks INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,envs_tasks_archive>")
