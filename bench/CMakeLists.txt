# The bench libraries, one per folder (also linked by tests/bench), and the `bench` executable.
#   bench_cli       command-line helpers and the progress bar            (bench/cli/)
#   bench_demos     expert episodes and the HDF5 demonstration file       (bench/demos/)
#   bench_pipeline  the sweep's config, stages and records (`bench run`)  (bench/pipeline/)
#   bench_analysis  IQM, rliable statistics and the report's conclusions  (bench/analysis/)
#   bench_report    the report's tables, plots and index.html (`bench report`) (bench/report/)
#   bench_launch    a sweep's cells as processes: local and SLURM          (bench/launch/)
file(GLOB BENCH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(bench_cli ${BENCH_CLI_SOURCES})
target_link_libraries(bench_cli PUBLIC envs_tasks)
if(TARGET CLI11::CLI11)
  target_link_libraries(bench_cli PUBLIC CLI11::CLI11)
endif()

file(GLOB BENCH_DEMOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/demos/*.cpp)
add_library(bench_demos ${BENCH_DEMOS_SOURCES})
target_include_directories(bench_demos PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(bench_demos PUBLIC envs_tasks opencv_core opencv_imgproc ${HDF5_CXX_LIBRARIES}
  nlohmann_json::nlohmann_json Threads::Threads)

# The sweep trains policies on encoder features.
file(GLOB BENCH_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp)
add_library(bench_pipeline ${BENCH_PIPELINE_SOURCES})
target_link_libraries(bench_pipeline PUBLIC bench_demos bench_cli policy encoder yaml-cpp
  nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(bench_pipeline PRIVATE MB_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")

file(GLOB BENCH_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp)
add_library(bench_analysis ${BENCH_ANALYSIS_SOURCES})
target_link_libraries(bench_analysis PUBLIC bench_pipeline Threads::Threads)

file(GLOB BENCH_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
add_library(bench_report ${BENCH_REPORT_SOURCES})
target_link_libraries(bench_report PUBLIC bench_analysis)

file(GLOB BENCH_LAUNCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/launch/*.cpp)
add_library(bench_launch ${BENCH_LAUNCH_SOURCES})
target_link_libraries(bench_launch PUBLIC bench_pipeline)

# The bench executable: main.cpp plus one file per subcommand (each registers itself).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bench ${BENCH_SOURCES})
target_link_libraries(bench PRIVATE envs_tasks bench_cli bench_demos bench_pipeline bench_analysis bench_report
  bench_launch opencv_imgcodecs opencv_videoio)
if(TARGET encoder)
  target_link_libraries(bench PRIVATE encoder)
endif()
