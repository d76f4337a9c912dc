# Tests. Unit tests need no Vulkan device; device tests (label "device") render
# on lavapipe with the validation layer on, where any message fails the test.
include(GoogleTest)

add_executable(vkphong_unit_tests
  reference_test.cpp
  image_test.cpp
)
target_link_libraries(vkphong_unit_tests PRIVATE vkphong_core GTest::gtest_main)
gtest_discover_tests(vkphong_unit_tests DISCOVERY_MODE PRE_TEST)

add_test(NAME scene_generator_reproduces_scenes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_scene_generator.sh ${CMAKE_SOURCE_DIR})
