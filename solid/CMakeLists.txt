add_library(floesph_solid SfdiGradient.cpp SolidSolver.cpp PlateBuilder.cpp TeamPairList.cpp)
target_link_libraries(floesph_solid PUBLIC floesph_core PRIVATE floesph_warnings)
