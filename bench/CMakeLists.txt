# Support library of the bench commands (demo files, episodes, progress), also used by tests.
file(GLOB BENCH_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(bench_support ${BENCH_SUPPORT_SOURCES})
target_include_directories(bench_support PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(bench_support PUBLIC envs_tasks opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio
  ${HDF5_CXX_LIBRARIES} nlohmann_json::nlohmann_json Threads::Threads)
if(TARGET CLI11::CLI11)
  target_link_libraries(bench_support PUBLIC CLI11::CLI11)
endif()
# The sweep (run_config, sweep, evaluate, stats) trains policies on encoder features.
target_link_libraries(bench_support PUBLIC policy encoder yaml-cpp)
target_compile_definitions(bench_support PRIVATE MB_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")

# The bench executable: main.cpp plus one file per subcommand (each registers itself).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bench ${BENCH_SOURCES})
target_link_libraries(bench PRIVATE envs_tasks bench_support)
if(TARGET encoder)
  target_link_libraries(bench PRIVATE encoder)
endif()
