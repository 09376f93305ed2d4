cmake_minimum_required(VERSION 3.16)
project(primseg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The same core target builds natively (CLI, tests, benchmarks) and with Emscripten (wasm/).
add_subdirectory(core)

if(EMSCRIPTEN)
  add_subdirectory(wasm)
else()
  add_subdirectory(cli)
  add_subdirectory(bench)
  option(PRIMSEG_BUILD_TESTS "Build the GoogleTest suite" ON)
  if(PRIMSEG_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()
