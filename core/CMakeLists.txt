# Pure C++17 + Eigen: no Emscripten, no printing, no exiting.
file(GLOB PRIMSEG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(primseg_core STATIC ${PRIMSEG_CORE_SOURCES})
target_include_directories(primseg_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(primseg_core PUBLIC Eigen3::Eigen)
target_compile_definitions(primseg_core PUBLIC PRIMSEG_VERSION="${PROJECT_VERSION}")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(primseg_core PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endif()
