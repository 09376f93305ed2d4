# Binding layer only: embind declarations and typed-array conversion over primseg_core.
# Built by scripts/build-wasm.sh (emcmake cmake -S . -B build-wasm).
file(GLOB PRIMSEG_WASM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(primseg_wasm ${PRIMSEG_WASM_SOURCES})
target_link_libraries(primseg_wasm PRIVATE primseg_core)
target_compile_options(primseg_wasm PRIVATE -Wall -Wextra -Wpedantic -Wshadow)

# One ES module usable from a page, a worker and node (node must pass `wasmBinary`).
# No exception crosses into JS: the bindings return error objects instead.
set(PRIMSEG_WASM_LINK_FLAGS
    --bind
    -O3
    -sEXPORT_ES6=1
    -sMODULARIZE=1
    -sEXPORT_NAME=createPrimsegModule
    -sENVIRONMENT=web,worker,node
    -sALLOW_MEMORY_GROWTH=1
    -sINITIAL_MEMORY=33554432
    -sMAXIMUM_MEMORY=4294967296
    -sFILESYSTEM=0)
string(REPLACE ";" " " PRIMSEG_WASM_LINK_FLAGS_STRING "${PRIMSEG_WASM_LINK_FLAGS}")
set_target_properties(primseg_wasm PROPERTIES
  SUFFIX ".js"
  LINK_FLAGS "${PRIMSEG_WASM_LINK_FLAGS_STRING}"
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
