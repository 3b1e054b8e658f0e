# The sanitizer pass (MB_SANITIZE, MB_FUZZ; tools/sanitize): the parsers of
# input files and their unit tests, built without libtorch, and one libFuzzer target per parser.
#   parser_tests      tests/bench/run_config_test.cpp and demo_file_test.cpp over the two parsers
#   *_fuzz            libFuzzer targets (MB_FUZZ only), seeds in corpus/<name>/
#   fuzz_make_corpus  writes the binary seeds (corpus/demo_file, corpus/clip)

# The run config and demonstration file parsers, compiled here apart from bench_pipeline (which
# links libtorch) and bench_demos (which links the tasks).
add_library(sanitize_run_config STATIC ${CMAKE_SOURCE_DIR}/bench/pipeline/run_config.cpp)
target_link_libraries(sanitize_run_config PUBLIC envs_renderer yaml-cpp)
target_compile_definitions(sanitize_run_config PRIVATE MB_CONFIG_DIR="${CMAKE_SOURCE_DIR}/bench/configs")
add_library(sanitize_demo_file STATIC ${CMAKE_SOURCE_DIR}/bench/demos/demo_file.cpp)
target_include_directories(sanitize_demo_file PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(sanitize_demo_file PUBLIC Eigen3::Eigen opencv_core ${HDF5_CXX_LIBRARIES}
  nlohmann_json::nlohmann_json)

add_executable(parser_tests ${CMAKE_SOURCE_DIR}/tests/bench/run_config_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/bench/demo_file_test.cpp ${CMAKE_SOURCE_DIR}/tests/bench/damaged_demo_file_test.cpp)
target_link_libraries(parser_tests PRIVATE sanitize_run_config sanitize_demo_file GTest::gtest_main Threads::Threads)
target_compile_definitions(parser_tests PRIVATE MB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(fuzz_make_corpus make_corpus.cpp)
target_link_libraries(fuzz_make_corpus PRIVATE sanitize_demo_file encoder_datasets)

if(MB_FUZZ)
  function(mb_add_fuzzer name)
    add_executable(${name}_fuzz ${name}_fuzz.cpp)
    target_link_libraries(${name}_fuzz PRIVATE ${ARGN})
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  endfunction()
  mb_add_fuzzer(urdf envs_physics)
  mb_add_fuzzer(run_config sanitize_run_config)
  mb_add_fuzzer(demo_file sanitize_demo_file)
  mb_add_fuzzer(clip encoder_datasets)
  mb_add_fuzzer(epic_csv encoder_datasets opencv_imgcodecs opencv_core)
  # The checkpoint reader builds libtorch tensors as it unpickles, so its target links libtorch.
  if(TARGET torch)
    mb_add_fuzzer(checkpoint torch ZLIB::ZLIB)
    target_sources(checkpoint_fuzz PRIVATE ${CMAKE_SOURCE_DIR}/encoder/checkpoint.cpp ${CMAKE_SOURCE_DIR}/encoder/resnet.cpp)
    add_executable(fuzz_make_checkpoint_corpus make_checkpoint_corpus.cpp)
    target_link_libraries(fuzz_make_checkpoint_corpus PRIVATE torch)
  endif()
endif()
