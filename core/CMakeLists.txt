add_library(floesph_core CellGrid.cpp NeighbourList.cpp ColouredPairs.cpp Clock.cpp)
target_include_directories(floesph_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(floesph_core PUBLIC FLOESPH_DIM=${FLOESPH_DIM})
target_link_libraries(floesph_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE floesph_warnings)
