include(GoogleTest)

# One test executable per module; each links only that module and what it depends on.
function(floesph_unit_tests name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main floesph_warnings)
  # tests/support: helpers shared by every test executable (TempDir.hpp).
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  # Passive OpenMP waiting: tests may share the cores (ctest -j), and spinning threads that
  # wait for a descheduled one slow everything down.
  gtest_discover_tests(${name} PROPERTIES LABELS unit ENVIRONMENT OMP_WAIT_POLICY=PASSIVE DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB CORE_TESTS CONFIGURE_DEPENDS core/*.cpp)
floesph_unit_tests(test_core SOURCES ${CORE_TESTS} LIBS floesph_core)
file(GLOB FLUID_TESTS CONFIGURE_DEPENDS fluid/*.cpp)
if(FLUID_TESTS)
  floesph_unit_tests(test_fluid SOURCES ${FLUID_TESTS} LIBS floesph_fluid)
endif()
if(TARGET floesph_waves)
  file(GLOB WAVES_TESTS CONFIGURE_DEPENDS waves/*.cpp)
  floesph_unit_tests(test_waves SOURCES ${WAVES_TESTS} LIBS floesph_waves)
endif()
if(TARGET floesph_solid)
  file(GLOB SOLID_TESTS CONFIGURE_DEPENDS solid/*.cpp)
  floesph_unit_tests(test_solid SOURCES ${SOLID_TESTS} LIBS floesph_solid)
endif()
if(TARGET floesph_coupling)
  file(GLOB COUPLING_TESTS CONFIGURE_DEPENDS coupling/*.cpp)
  floesph_unit_tests(test_coupling SOURCES ${COUPLING_TESTS} LIBS floesph_coupling)
endif()
file(GLOB APPS_TESTS CONFIGURE_DEPENDS apps/*.cpp)
if(APPS_TESTS)
  # Until the app target exists the apps tests cover the output layer alone; they read the
  # snapshots back with the HDF5 C API, hence HDF5 here.
  if(TARGET floesph_app)
    set(APPS_LIB floesph_app)
  else()
    set(APPS_LIB floesph_io)
  endif()
  floesph_unit_tests(test_apps SOURCES ${APPS_TESTS} LIBS ${APPS_LIB} HDF5::HDF5)
  if(TARGET floesph)
    # the CLI tests run the real executable
    target_compile_definitions(test_apps PRIVATE FLOESPH_EXE="$<TARGET_FILE:floesph>"
                                                FLOESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(test_apps floesph)
  endif()
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regression/CMakeLists.txt)
  add_subdirectory(regression)
endif()

# The Python post-processing and theory references (post/tests, unittest, Debian's python3 with
# numpy, scipy, matplotlib, h5py; about 10 s). Run from the source root so that post/ is the
# top-level folder; no bytecode is written into the source tree.
add_test(NAME post_python_tests
         COMMAND /usr/bin/python3 -m unittest discover -s post/tests -t post
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(post_python_tests PROPERTIES LABELS unit TIMEOUT 120
                     ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")

# Input that cannot crash (issue 16 item 4): mutated copies of every shipped case file run by
# floesph under a time and memory limit; a few minutes, label fuzz, not in the default command
# (`ctest --preset fuzz`; docs/RELIABILITY.md).
if(TARGET floesph)
  add_test(NAME fuzz_case_files
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_cases.py
                   --binary $<TARGET_FILE:floesph> --cases ${PROJECT_SOURCE_DIR}/cases
                   --budget 240 --per-run 6 --seed 1)
  set_tests_properties(fuzz_case_files PROPERTIES LABELS fuzz TIMEOUT 600)
endif()
