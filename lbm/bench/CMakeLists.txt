add_executable(lbm-bench lbm_bench.cpp)
target_link_libraries(lbm-bench PRIVATE lbm)
