add_library(floesph_solid SfdiGradient.cpp SolidSolver.cpp PlateBuilder.cpp TeamPairList.cpp
  BodyMotion.cpp ExternalLoad.cpp MooringLine.cpp PointLoad.cpp)
target_link_libraries(floesph_solid PUBLIC floesph_core PRIVATE floesph_warnings)
