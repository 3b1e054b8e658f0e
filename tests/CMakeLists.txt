# One GoogleTest executable per folder, named <folder>_tests, linked with the libraries it needs.
include(GoogleTest)
function(mb_add_tests folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${folder}_tests ${sources})
  target_link_libraries(${folder}_tests PRIVATE ${ARGN} GTest::gtest_main Threads::Threads)
  target_compile_definitions(${folder}_tests PRIVATE
    MB_BENCH_EXE="$<TARGET_FILE:bench>" MB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${folder}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

mb_add_tests(physics envs_robots)
mb_add_tests(robots envs_controllers)
mb_add_tests(renderer envs_renderer)
mb_add_tests(assets envs_physics)
mb_add_tests(tasks envs_tasks)
mb_add_tests(bench envs_tasks bench_cli bench_demos bench_pipeline bench_analysis bench_launch)
mb_add_tests(synth envs_synth)
if(TARGET encoder)
  mb_add_tests(encoder encoder)
  mb_add_tests(datasets encoder_datasets opencv_imgcodecs opencv_core)
  mb_add_tests(pretrain encoder_pretrain envs_synth)
endif()
if(TARGET policy)
  mb_add_tests(policy policy)
endif()
# The Python module (python/; docs/python.md): each tests/python/test_*.py as one unittest run
# by the Python the module is built for, with the module's folder on PYTHONPATH (label python).
if(TARGET motionbench_core)
  file(GLOB MB_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${MB_PYTHON_TESTS})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME python_${name} COMMAND ${MB_PYTHON_EXECUTABLE} -m unittest -v ${name}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${MB_PYTHON_DIR};MB_BENCH_EXE=$<TARGET_FILE:bench>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()

# `bench run --launcher slurm` against a real single-node cluster (tools/slurm-local; label slurm;
# skipped, exit 77, where SLURM is not installed or not root).
add_test(NAME slurm_sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.sh $<TARGET_FILE:bench>
  ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_sweep PROPERTIES LABELS slurm TIMEOUT 900 SKIP_RETURN_CODE 77)

# The sanitizer pass (MB_SANITIZE; tools/sanitize): the parsers' tests and fuzz targets without libtorch.
if(MB_SANITIZE)
  add_subdirectory(fuzz)
endif()
