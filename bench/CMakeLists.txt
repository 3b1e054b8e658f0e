# The bench executable: main.cpp plus one file per subcommand (each registers itself).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bench ${BENCH_SOURCES})
target_link_libraries(bench PRIVATE envs_tasks bench_support)
if(TARGET encoder)
  target_link_libraries(bench PRIVATE encoder)
endif()
