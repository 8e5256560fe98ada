add_executable(lbm-run lbm_run.cpp scene_file.cpp)
target_link_libraries(lbm-run PRIVATE lbm)
