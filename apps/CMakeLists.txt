add_subdirectory(io)

# The commit the sources are at, refreshed at every build (the header is rewritten only when
# the id changes): run.json's "source" and `floesph --version` name it.
set(FLOESPH_SOURCE_ID_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/SourceIdGenerated.hpp)
add_custom_target(floesph_source_id
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${FLOESPH_SOURCE_ID_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/SourceId.cmake
  BYPRODUCTS ${FLOESPH_SOURCE_ID_HEADER}
  COMMENT "Source id"
  VERBATIM)

add_library(floesph_app BodyWatch.cpp CaseLoads.cpp CaseSchema.cpp CaseConfig.cpp CaseBuilder.cpp Compare.cpp CoupledCase.cpp Interrupt.cpp Probes.cpp ProbeLine.cpp Plots.cpp RestartState.cpp Resume.cpp Run.cpp RunLoop.cpp SolidProbes.cpp SolidCase.cpp Simulation.cpp SourceId.cpp TipError.cpp TipReferences.cpp)
target_link_libraries(floesph_app PUBLIC floesph_fluid floesph_waves floesph_solid floesph_coupling floesph_io Boost::program_options PRIVATE floesph_warnings)
target_include_directories(floesph_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(floesph_app floesph_source_id)
target_compile_definitions(floesph_app PRIVATE
  FLOESPH_VERSION="${PROJECT_VERSION}"
  FLOESPH_POST_DIR="${PROJECT_SOURCE_DIR}/post")

add_executable(floesph main.cpp)
target_link_libraries(floesph PRIVATE floesph_app floesph_warnings)
target_compile_definitions(floesph PRIVATE FLOESPH_VERSION="${PROJECT_VERSION}")
set_target_properties(floesph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
