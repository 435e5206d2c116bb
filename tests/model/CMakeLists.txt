add_executable(test_model test_id_index.cpp)
target_link_libraries(test_model PRIVATE crumple::model GTest::gtest_main)
gtest_discover_tests(test_model TEST_PREFIX "model.")
