# Reduced-resolution runs of real cases, compared with their references. Label "regression":
# excluded from the default test command; run with `ctest --preset regression`.
add_executable(test_regression RegressionTest.cpp)
target_link_libraries(test_regression PRIVATE floesph_waves GTest::gtest GTest::gtest_main floesph_warnings)
target_include_directories(test_regression PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_regression PRIVATE
  FLOESPH_EXE="$<TARGET_FILE:floesph>"
  FLOESPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_regression floesph)
# Passive OpenMP waiting, as for the unit tests: under ctest -j each run's spinning threads
# wait for descheduled ones (the hydrostatic tank took 35 s alone on a loaded machine, 10.7 s
# passive, docs/RELIABILITY.md).
gtest_discover_tests(test_regression PROPERTIES LABELS regression TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE
                     DISCOVERY_TIMEOUT 60)
