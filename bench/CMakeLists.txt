# bench/: benchmark programs that print tables (never timed assertions).
add_executable(bspcsg_bench_pairs pairs.cpp)
target_link_libraries(bspcsg_bench_pairs PRIVATE bspcsg_runtime bspcsg_io)
target_include_directories(bspcsg_bench_pairs PRIVATE ${CMAKE_SOURCE_DIR}/compiler)
