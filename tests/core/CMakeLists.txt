add_executable(test_core test_source.cpp)
target_link_libraries(test_core PRIVATE crumple::core GTest::gtest_main)
gtest_discover_tests(test_core TEST_PREFIX "core.")
