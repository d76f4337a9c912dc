# Tests. Unit tests need no Vulkan device; device tests (label "device") render
# on lavapipe with the validation layer on, where any message fails the test.
include(GoogleTest)

add_executable(vkphong_unit_tests
  reference_test.cpp
  loader_test.cpp
  loader_robustness_test.cpp
  instancing_loader_test.cpp
  encoded_fixtures.cpp
  gltf_bytes.cpp
  material_maps_loader_test.cpp
  material_maps_reference_test.cpp
  pbr_mapping_test.cpp
  crash_replay_test.cpp
  gltf_writer.cpp
  assets.cpp
  bench_fit_test.cpp
  info_json_test.cpp
  lights_camera_test.cpp
  mip_chain_test.cpp
  frame_memory_test.cpp
  normal_fallback_test.cpp
  provoking_layout_test.cpp
  environment_test.cpp
  image_based_light_test.cpp
  png_data.cpp
  regress_thresholds_test.cpp
  animation_test.cpp
  animated_scene_test.cpp
  light_tiles_test.cpp
  descriptor_bindings_test.cpp
)
# The encoders the loader tests write their images and compressed geometry with.
target_link_libraries(vkphong_unit_tests PRIVATE vkphong_core GTest::gtest_main ${VKPHONG_LOADER_LIBRARIES})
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
  gltf_bytes.cpp
  render_closed_form_test.cpp
  environment_render_test.cpp
  instancing_test.cpp
  points_lines_test.cpp
  render_scenes_test.cpp
  plane_scene.cpp
  lighting_model_test.cpp
  light_tiles_render_test.cpp
  pbr_tint_unlit_test.cpp
  extremes_test.cpp
  specialization_test.cpp
  baked_constants_test.cpp
  normal_fallback_render_test.cpp
  camera_render_test.cpp
  bench_test.cpp
  texture_alpha_test.cpp
  texture_filtering_test.cpp
  texture_upload_test.cpp
  textured_quads.cpp
  material_maps_test.cpp
  png_data.cpp
  hybrid_test.cpp
  reduced_normals_test.cpp
  render_target_test.cpp
  frame_clear_test.cpp
  fast_phong_test.cpp
  fast_phong_closed_form_test.cpp
  fast_phong_sphere_test.cpp
  validation_log_test.cpp
  animated_render_test.cpp
  skinning_render_test.cpp
  assets.cpp
)
target_link_libraries(vkphong_device_tests PRIVATE vkphong_core GTest::gtest_main ZLIB::ZLIB)
target_include_directories(vkphong_device_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vkphong_device_tests PRIVATE VKPHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                   VKPHONG_SHADER_OUT="${SHADER_OUT}")
gtest_discover_tests(vkphong_device_tests DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS device ENVIRONMENT "VKPHONG_VALIDATION=1")

# The command line end to end: usage, renders, and clean failures (exit 77: no Vulkan device).
add_test(NAME cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli PROPERTIES LABELS device ENVIRONMENT VKPHONG_VALIDATION=1 SKIP_RETURN_CODE 77)
# vkphong bench end to end: JSON/CSV keys, --color-format/--samples, bad values, a tiny sweep.
add_test(NAME bench_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
set_tests_properties(bench_cli PROPERTIES LABELS device ENVIRONMENT VKPHONG_VALIDATION=1 SKIP_RETURN_CODE 77)
# Safe outputs (docs/robustness.md "Outputs"): inputs, devices, FIFOs, symlinks, full disk, interrupts, regress confinement.
add_test(NAME outputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outputs_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
set_tests_properties(outputs PROPERTIES LABELS device ENVIRONMENT VKPHONG_VALIDATION=1 SKIP_RETURN_CODE 77)
# Inputs that are not the user's (docs/robustness.md): hostile manifests, shard folders, OUT folders, FIFOs.
add_test(NAME hostile_inputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
set_tests_properties(hostile_inputs PROPERTIES LABELS device ENVIRONMENT VKPHONG_VALIDATION=1 SKIP_RETURN_CODE 77)

# FLIP against closed forms and the reference implementation's numbers: no device.
add_executable(vkphong_flip_tests flip_test.cpp auto_shading_test.cpp)
target_link_libraries(vkphong_flip_tests PRIVATE vkphong_core GTest::gtest_main)
gtest_discover_tests(vkphong_flip_tests DISCOVERY_MODE PRE_TEST)

# Image comparison, heatmap, regress manifest and reports: no device.
add_executable(vkphong_compare_tests compare_test.cpp sharding_test.cpp regress_device_goldens_test.cpp)
target_link_libraries(vkphong_compare_tests PRIVATE vkphong_core GTest::gtest_main)
gtest_discover_tests(vkphong_compare_tests DISCOVERY_MODE PRE_TEST)

# render --time/--times/--orbit/--animation and info's animations, end to end on a generated file.
add_test(NAME animation_cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/animation_cli_test.py $<TARGET_FILE:vkphong>)
set_tests_properties(animation_cli PROPERTIES LABELS device ENVIRONMENT VKPHONG_VALIDATION=1 SKIP_RETURN_CODE 77)
# vkphong diff against OpenImageIO's idiff (openimageio-tools) on the same pairs: exit 77 (skip) without idiff.
add_test(NAME diff_vs_idiff
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/diff_vs_idiff_test.py $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
set_tests_properties(diff_vs_idiff PROPERTIES SKIP_RETURN_CODE 77)
# diff --metric flip and regress's "flip" thresholds end to end.
add_test(NAME flip_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flip_cli_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
set_tests_properties(flip_cli PROPERTIES LABELS device ENVIRONMENT VKPHONG_VALIDATION=1 SKIP_RETURN_CODE 77)
# vkphong regress: our goldens, --update, shards, reports; the thresholds' sensitivity; the HTML report in Chromium.
foreach(t regress regress_sensitivity report_chromium)
  add_test(NAME ${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
  set_tests_properties(${t} PROPERTIES LABELS device ENVIRONMENT VKPHONG_VALIDATION=1 SKIP_RETURN_CODE 77)
endforeach()
# tools/bench_fit.py (the cost-model fit, the error-budget frontier) on synthetic data with a known answer.
add_test(NAME bench_fit_script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_fit_script_test.py ${CMAKE_SOURCE_DIR})
set_tests_properties(bench_fit_script PROPERTIES SKIP_RETURN_CODE 77)

# tools/peer-bench.sh's helpers without X, glmark2 or a device: the glmark2/vkmark result
# parsers on sample outputs, the glmark2 shading scene as glTF, the report's ratio.
add_test(NAME peer_bench
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/peer_bench_test.py ${CMAKE_SOURCE_DIR})

# Packaging and CI integration (cmake/packaging.cmake, docs/regression.md): the bash completion against
# every --help; the CI examples in docs/regression.md parse; CI sharding variables and --merge end to end;
# cmake --install and cpack -G DEB, then a render from the installed copy.
add_test(NAME build_info COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_info_test.sh ${CMAKE_SOURCE_DIR})
add_test(NAME shader_permutations
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shader_permutations_test.sh ${CMAKE_SOURCE_DIR} ${SHADER_OUT})
add_test(NAME completion COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.sh $<TARGET_FILE:vkphong>
                                  ${CMAKE_SOURCE_DIR}/README.md)
add_test(NAME ci_examples COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ci_examples_test.py ${CMAKE_SOURCE_DIR} $<TARGET_FILE:vkphong>)
set_tests_properties(ci_examples PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME regress_ci COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regress_ci_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
add_test(NAME report_views_chromium COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_views_chromium_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
add_test(NAME regress_masks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regress_masks_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
add_test(NAME regress_github COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regress_github_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
add_test(NAME regress_devices COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regress_devices_test.sh $<TARGET_FILE:vkphong> ${CMAKE_SOURCE_DIR})
add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(regress_ci regress_github regress_devices regress_masks report_views_chromium install PROPERTIES LABELS device ENVIRONMENT VKPHONG_VALIDATION=1 SKIP_RETURN_CODE 77)

# CI=true makes regress keep a missing golden a failure, never written; these
# tests write their own goldens in temporary folders, as a developer does.
set_tests_properties(outputs hostile_inputs regress report_chromium regress_ci PROPERTIES
                     ENVIRONMENT_MODIFICATION "CI=unset:")
