# The standalone MPI D3Q19 lattice-Boltzmann library (namespace lbm). No LIGGGHTS include anywhere in here.
file(GLOB LBM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lbm STATIC ${LBM_SOURCES})
target_include_directories(lbm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(lbm SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(lbm PUBLIC MPI::MPI_CXX ${HDF5_C_LIBRARIES})
target_compile_options(lbm PRIVATE -O3)
set_target_properties(lbm PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(apps)
add_subdirectory(bench)
if(LBM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
