find_package(GTest REQUIRED)
include(GoogleTest)

# One test file per core module, all in one executable.
file(GLOB PRIMSEG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/native/*.cpp)
add_executable(primseg_tests ${PRIMSEG_TEST_SOURCES})
target_include_directories(primseg_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/native
                                                 ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(primseg_tests PRIVATE primseg_core GTest::gtest GTest::gtest_main)
target_compile_options(primseg_tests PRIVATE -Wall -Wextra)
# Real meshes live beside the repository; tests that need them skip when it is absent.
target_compile_definitions(primseg_tests PRIVATE
  PRIMSEG_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  PRIMSEG_CLI_PATH="$<TARGET_FILE:primseg>")
gtest_discover_tests(primseg_tests DISCOVERY_TIMEOUT 60)
add_dependencies(primseg_tests primseg)
