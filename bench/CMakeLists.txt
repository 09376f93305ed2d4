# Benchmark programs (never unit tests). Each bench/*.cpp becomes one executable.
file(GLOB PRIMSEG_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${PRIMSEG_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE primseg_core)
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
