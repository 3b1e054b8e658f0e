# The Python module `motionbench` (docs/python.md): the C++ extension `motionbench._core` (src/)
# and the pure-Python package around it (motionbench/), assembled in build/python/motionbench so
# that PYTHONPATH=build/python imports it. Needs pybind11's CMake config (Debian: pybind11-dev
# python3-pybind11) and Python's headers; without them the rest of the project builds as usual.
# The extension links only the libtorch-free libraries: the tasks and the demonstration file.
if(MB_SANITIZE)
  message(STATUS "motionbench Python module: not built in a sanitizer tree")
  return()
endif()

# Debian's /usr/bin/python3 (the one with python3-numpy, python3-torch) unless told otherwise.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "motionbench Python module: NOT built (needs Python 3 headers and pybind11: "
                 "apt-get install python3-dev pybind11-dev python3-pybind11)")
  return()
endif()
message(STATUS "motionbench Python module: built for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

set(MB_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "Folder to put on PYTHONPATH for `import motionbench`")
set(MB_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "The Python the module is built for")

# The static libraries the extension links go into a shared object, so they are compiled
# position-independent (-fPIC) here; the bench executable links the same archives.
set_target_properties(envs_physics envs_robots envs_controllers envs_renderer envs_tasks_archive bench_demos
  PROPERTIES POSITION_INDEPENDENT_CODE ON)
file(GLOB MB_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimization or stripping (quicker links on small machines).
pybind11_add_module(motionbench_core MODULE NO_EXTRAS ${MB_PYTHON_SOURCES})
set_target_properties(motionbench_core PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${MB_PYTHON_DIR}/motionbench)
target_link_libraries(motionbench_core PRIVATE envs_tasks bench_demos)

# The package's Python files, copied beside the extension whenever they change.
file(GLOB MB_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/motionbench/*.py)
set(copied)
foreach(f ${MB_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${MB_PYTHON_DIR}/motionbench/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${MB_PYTHON_DIR}/motionbench/${name}
    DEPENDS ${f} COMMENT "motionbench/${name}")
  list(APPEND copied ${MB_PYTHON_DIR}/motionbench/${name})
endforeach()
add_custom_target(motionbench_python ALL DEPENDS ${copied})
add_dependencies(motionbench_core motionbench_python)
