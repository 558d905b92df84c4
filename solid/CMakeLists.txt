add_library(floesph_solid SfdiGradient.cpp SolidSolver.cpp SolidSolverLattice.cpp PlateBuilder.cpp PlateLattice.cpp TeamPairList.cpp
  BodyMotion.cpp ExternalLoad.cpp MooringLine.cpp PointLoad.cpp)
target_link_libraries(floesph_solid PUBLIC floesph_core PRIVATE floesph_warnings)
# The lattice's momentum loop takes a square root per slot: without errno to set, GCC emits
# the vector instruction instead of a call (no result changes; nothing here reads errno).
set_source_files_properties(PlateLattice.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
