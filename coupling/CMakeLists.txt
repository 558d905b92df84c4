add_library(floesph_coupling
  CoupledStepper.cpp
  InterfaceGeometry.cpp
  SchemeTable.cpp
  SubCycle.cpp
  SubStepLoads.cpp
  schemes/Amini2011.cpp
  schemes/Antoci2007.cpp
  schemes/FluidSampling.cpp
  schemes/He2017.cpp
  schemes/ParedesImas2013.cpp
  schemes/Zhang2019.cpp)
target_link_libraries(floesph_coupling PUBLIC floesph_fluid floesph_solid PRIVATE floesph_warnings)
