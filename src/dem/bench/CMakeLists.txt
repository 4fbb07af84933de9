# Benchmark: a plain timing main that prints particle-steps/s (libdem and LIGGGHTS side by side).
add_executable(demBench demBench.cpp)
target_link_libraries(demBench PRIVATE dem)
target_compile_options(demBench PRIVATE ${LSFB_ARCH_FLAGS})
get_filename_component(_ligdir "${CMAKE_CURRENT_SOURCE_DIR}/liggghts" ABSOLUTE)
target_compile_definitions(demBench PRIVATE LSFB_LIGGGHTS_DIR="${_ligdir}")
set_target_properties(demBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${LSFB_APPBIN}
                      BUILD_RPATH ${LSFB_LIBBIN})
