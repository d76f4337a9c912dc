# Tests. Unit tests need no Vulkan device; device tests (label "device") render
# on lavapipe with the validation layer on, where any message fails the test.
include(GoogleTest)

add_executable(vkphong_unit_tests
  reference_test.cpp
  loader_test.cpp
  gltf_writer.cpp
  assets.cpp
)
target_link_libraries(vkphong_unit_tests PRIVATE vkphong_core GTest::gtest_main)
target_include_directories(vkphong_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vkphong_unit_tests PRIVATE VKPHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(vkphong_unit_tests DISCOVERY_MODE PRE_TEST)

add_test(NAME scene_generator_reproduces_scenes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_scene_generator.sh ${CMAKE_SOURCE_DIR})

# Image I/O alone: it defines the stb decoder itself, so it must not link the core (tinygltf has one too).
add_executable(vkphong_image_tests image_test.cpp)
target_link_libraries(vkphong_image_tests PRIVATE vkphong_image GTest::gtest_main)
gtest_discover_tests(vkphong_image_tests DISCOVERY_MODE PRE_TEST)

add_executable(vkphong_device_tests
  gltf_writer.cpp
  render_closed_form_test.cpp
  render_scenes_test.cpp
)
target_link_libraries(vkphong_device_tests PRIVATE vkphong_core GTest::gtest_main)
target_include_directories(vkphong_device_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vkphong_device_tests PRIVATE VKPHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(vkphong_device_tests DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS device ENVIRONMENT "VKPHONG_VALIDATION=1")

# The command line end to end: usage, renders, and clean failures (exit 77: no Vulkan device).
add_test(NAME cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli PROPERTIES LABELS device ENVIRONMENT VKPHONG_VALIDATION=1 SKIP_RETURN_CODE 77)
