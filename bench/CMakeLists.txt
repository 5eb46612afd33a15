# bench/: benchmark programs that print tables (never timed assertions).
add_executable(bspcsg_bench_pairs pairs.cpp)
target_link_libraries(bspcsg_bench_pairs PRIVATE bspcsg_runtime bspcsg_io)
target_include_directories(bspcsg_bench_pairs PRIVATE ${CMAKE_SOURCE_DIR}/compiler)

# Tables 1 and 2 of the paper: Alg. 2 (the kernel's MergeTrees) against a Naylor et al. 1990
# baseline merge on the same trees. Uses the kernel's private core (runtime/src).
find_package(Boost REQUIRED)
add_library(bspcsg_bench_core STATIC bench_core.cpp naylor.cpp)
target_include_directories(bspcsg_bench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                    ${CMAKE_SOURCE_DIR}/runtime/src)
target_link_libraries(bspcsg_bench_core PUBLIC bspcsg_runtime Boost::headers)
add_executable(bspcsg_bench_paper paper_tables.cpp)
target_link_libraries(bspcsg_bench_paper PRIVATE bspcsg_bench_core bspcsg_io)
target_include_directories(bspcsg_bench_paper PRIVATE ${CMAKE_SOURCE_DIR}/compiler)
