add_subdirectory(io)

add_library(floesph_app BodyWatch.cpp CaseLoads.cpp CaseSchema.cpp CaseConfig.cpp CaseBuilder.cpp Compare.cpp CoupledCase.cpp Interrupt.cpp Probes.cpp ProbeLine.cpp Plots.cpp RestartState.cpp Resume.cpp Run.cpp RunLoop.cpp SolidProbes.cpp SolidCase.cpp Simulation.cpp TipError.cpp TipReferences.cpp)
target_link_libraries(floesph_app PUBLIC floesph_fluid floesph_waves floesph_solid floesph_coupling floesph_io Boost::program_options PRIVATE floesph_warnings)
target_compile_definitions(floesph_app PRIVATE
  FLOESPH_VERSION="${PROJECT_VERSION}"
  FLOESPH_POST_DIR="${PROJECT_SOURCE_DIR}/post")

add_executable(floesph main.cpp)
target_link_libraries(floesph PRIVATE floesph_app floesph_warnings)
target_compile_definitions(floesph PRIVATE FLOESPH_VERSION="${PROJECT_VERSION}")
set_target_properties(floesph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
