cmake_minimum_required(VERSION 3.24)
project(motionbench LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
find_program(CCACHE ccache)
if(CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE})
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

# Where the assets live at run time; overridable with the MB_ASSETS environment variable.
set(MB_ASSET_DIR "${CMAKE_SOURCE_DIR}/assets")

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(HDF5 REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Bullet in double precision (Debian ships both; the -float64 libraries match BT_USE_DOUBLE_PRECISION).
find_path(BULLET_INCLUDE btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
foreach(lib LinearMath BulletCollision BulletDynamics)
  find_library(BULLET_${lib} NAMES ${lib}-float64 REQUIRED)
  list(APPEND BULLET64_LIBS ${BULLET_${lib}})
endforeach()
add_library(bullet64 INTERFACE)
target_include_directories(bullet64 SYSTEM INTERFACE ${BULLET_INCLUDE})
target_compile_definitions(bullet64 INTERFACE BT_USE_DOUBLE_PRECISION)
target_link_libraries(bullet64 INTERFACE ${BULLET_BulletDynamics} ${BULLET_BulletCollision} ${BULLET_LinearMath})

include_directories(${CMAKE_SOURCE_DIR})

# Sanitizer and fuzzing builds (tools/sanitize configures them in build-asan/; docs/reliability.md).
# MB_SANITIZE instruments every target with AddressSanitizer and UndefinedBehaviorSanitizer (any
# undefined behaviour aborts); MB_FUZZ (clang only) adds libFuzzer's coverage to every target and
# the fuzz targets of tests/fuzz/. Only the libtorch-free parsers and their tests are meant to be
# built in such a tree.
option(MB_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies MB_SANITIZE)" OFF)
if(MB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MB_FUZZ needs clang's libFuzzer: configure with CXX=clang++")
  endif()
  set(MB_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(MB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-gline-tables-only)
  else()
    add_compile_options(-g1)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(envs)
if(EXISTS ${CMAKE_SOURCE_DIR}/encoder/CMakeLists.txt)
  add_subdirectory(encoder)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/policy/CMakeLists.txt)
  add_subdirectory(policy)
endif()
add_subdirectory(bench)
# The Python module motionbench (docs/python.md), where pybind11 is installed.
add_subdirectory(python)
# bench synth renders synthetic clips (envs_synth needs the clip datasets of encoder/).
target_link_libraries(bench PRIVATE envs_synth)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TARGET encoder_pretrain)
  target_link_libraries(bench PRIVATE encoder_pretrain)
endif()
