file(GLOB PRIMSEG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(primseg ${PRIMSEG_CLI_SOURCES})
target_link_libraries(primseg PRIVATE primseg_core)
target_compile_options(primseg PRIVATE -Wall -Wextra -Wpedantic)
# The CLI lives at build/primseg.
set_target_properties(primseg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
