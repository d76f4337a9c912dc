# Every source file of vkphong, one list per layer (the folders of renderer/),
# lowest first. CMakeLists.txt makes one static library of each list
# (vkphong_<layer>) linking only the layers below it, and
# cmake/check_layers.cmake fails the build on an include of a higher layer
# (the order: VKPHONG_LAYERS). tests/fuzz/CMakeLists.txt builds the loader's
# part of the scene layer alone, from VKPHONG_LOADER_SOURCES.
# A new .cpp is one line in its folder's list.
set(_r ${CMAKE_CURRENT_LIST_DIR})

# The include order, lowest first; folders on one line are one layer and may
# not include each other. shaders/ (top level) is the GLSL shared with the host:
# gpu_types.h, which includes nothing of renderer/.
set(VKPHONG_LAYERS "util shaders" "vk image" "scene" "reference shading" "requirements" "frame" "bench regress" "cli")

set(VKPHONG_UTIL_SOURCES
  ${_r}/util/interrupts.cpp    # the interrupt registries (image/atomic_file.cpp, regress's children)
  ${_r}/util/input_file.cpp    # reading files that may be planted (FIFOs, devices)
  ${_r}/util/utf8.cpp
  ${_r}/util/json_input.cpp)
set(VKPHONG_VK_SOURCES
  ${_r}/vk/check.cpp
  ${_r}/vk/context.cpp
  ${_r}/vk/validation_log.cpp
  ${_r}/vk/memory.cpp
  ${_r}/vk/buffer.cpp
  ${_r}/vk/image.cpp)
set(VKPHONG_IMAGE_SOURCES
  ${_r}/image/atomic_file.cpp
  ${_r}/image/exr.cpp
  ${_r}/image/exr_core_read.cpp
  ${_r}/image/luminance.cpp
  ${_r}/image/png.cpp
  ${_r}/image/tonemap.cpp
  ${_r}/image/compare.cpp
  ${_r}/image/heatmap.cpp
  ${_r}/image/flip.cpp
  ${_r}/image/flip_filters.cpp
  ${_r}/image/flip_convolve.cpp
  ${_r}/image/flip_ldr.cpp
  ${_r}/image/flip_hdr.cpp
  ${_r}/image/flip_heatmap.cpp
  ${_r}/image/flip_compare.cpp
  ${_r}/image/environment_map.cpp)
# The glTF loader: the part of the scene layer the fuzzer builds alone.
set(VKPHONG_LOADER_SOURCES
  ${_r}/scene/scene.cpp
  ${_r}/scene/camera.cpp
  ${_r}/scene/normals.cpp
  ${_r}/scene/gltf_loader.cpp
  ${_r}/scene/gltf_document.cpp
  ${_r}/scene/gltf_file_access.cpp
  ${_r}/scene/gltf_glb.cpp
  ${_r}/scene/gltf_buffers.cpp
  ${_r}/scene/gltf_images.cpp
  ${_r}/scene/gltf_meshes.cpp
  ${_r}/scene/gltf_instancing.cpp
  ${_r}/scene/gltf_cameras.cpp
  ${_r}/scene/gltf_lights.cpp
  ${_r}/scene/gltf_image_based_light.cpp
  ${_r}/scene/gltf_messages.cpp
  ${_r}/scene/gltf_draco.cpp
  ${_r}/scene/gltf_meshopt.cpp
  ${_r}/scene/gltf_accessors.cpp
  ${_r}/scene/gltf_animations.cpp
  ${_r}/scene/gltf_pose.cpp
  ${_r}/scene/gltf_deform.cpp
  ${_r}/scene/gltf_skin_binding.cpp
  ${_r}/scene/animation.cpp
  ${_r}/scene/pose.cpp
  ${_r}/scene/gltf_materials.cpp
  ${_r}/scene/gltf_values.cpp
  ${_r}/scene/pbr_mapping.cpp
  ${_r}/scene/data_uri.cpp
  ${_r}/scene/image_decode.cpp
  ${_r}/scene/tinygltf_impl.cpp)
set(VKPHONG_SCENE_SOURCES
  ${VKPHONG_LOADER_SOURCES}
  ${_r}/scene/default_lights.cpp
  ${_r}/scene/provoking_layout.cpp
  ${_r}/scene/primitive_shading.cpp
  ${_r}/scene/environment.cpp)
set(VKPHONG_REFERENCE_SOURCES
  ${_r}/reference/lighting.cpp
  ${_r}/reference/material_maps.cpp
  ${_r}/reference/gltf_brdf.cpp
  ${_r}/reference/environment.cpp
  ${_r}/reference/skinning.cpp)
set(VKPHONG_SHADING_SOURCES
  ${_r}/shading/embedded_spirv.cpp
  ${_r}/shading/pipelines.cpp
  ${_r}/shading/baked_constants.cpp
  ${_r}/shading/pipeline_cache.cpp
  ${_r}/shading/auto_shading.cpp
  ${_r}/shading/auto_triangle_terms.cpp)
set(VKPHONG_REQUIREMENTS_SOURCES
  ${_r}/requirements/requirements.cpp)
set(VKPHONG_FRAME_SOURCES
  ${_r}/frame/gpu_scene.cpp
  ${_r}/frame/gpu_skin.cpp
  ${_r}/frame/gpu_textures.cpp
  ${_r}/frame/texel_uses.cpp
  ${_r}/frame/mip_chain.cpp
  ${_r}/frame/frame_renderer.cpp
  ${_r}/frame/prepared_frame.cpp
  ${_r}/frame/frame_descriptors.cpp   # PreparedFrame's sets 0 and 1
  ${_r}/frame/frame_clears.cpp        # PreparedFrame's clear strategy
  ${_r}/frame/frame_queries.cpp       # PreparedFrame's timestamps and statistics
  ${_r}/frame/frame_recording.cpp     # PreparedFrame's command buffer
  ${_r}/frame/draw_recorder.cpp
  ${_r}/frame/attachment_readback.cpp
  ${_r}/frame/reduced_normals_pass.cpp
  ${_r}/frame/environment_layers.cpp
  ${_r}/frame/environment_pass.cpp
  ${_r}/frame/render_target.cpp
  ${_r}/frame/render_area.cpp
  ${_r}/frame/light_tiles.cpp
  ${_r}/frame/tiled_lighting.cpp
  ${_r}/frame/frame_memory.cpp)
set(VKPHONG_BENCH_SOURCES
  ${_r}/bench/procedural.cpp
  ${_r}/bench/error_metrics.cpp
  ${_r}/bench/exact_sphere.cpp
  ${_r}/bench/cost_model.cpp
  ${_r}/bench/time_stats.cpp
  ${_r}/bench/flops.cpp
  ${_r}/bench/scene_variants.cpp     # the sweep's points, checked
  ${_r}/bench/references.cpp
  ${_r}/bench/run_timing.cpp
  ${_r}/bench/auto_run.cpp
  ${_r}/bench/progress.cpp
  ${_r}/bench/run_fits.cpp
  ${_r}/bench/runner.cpp
  ${_r}/bench/vertex_order.cpp
  ${_r}/bench/skinning_cost.cpp
  ${_r}/bench/report.cpp)
set(VKPHONG_REGRESS_SOURCES
  ${_r}/regress/figures.cpp
  ${_r}/regress/flip_figures.cpp
  ${_r}/regress/flip_thresholds.cpp
  ${_r}/regress/manifest.cpp
  ${_r}/regress/runner.cpp
  ${_r}/regress/case_folder.cpp
  ${_r}/regress/results_file.cpp
  ${_r}/regress/junit.cpp
  ${_r}/regress/html.cpp
  ${_r}/regress/ci_annotations.cpp
  ${_r}/regress/golden_lookup.cpp
  ${_r}/regress/device_goldens.cpp
  ${_r}/regress/masks.cpp
  ${_r}/regress/percentile_check.cpp
  ${_r}/regress/report_views.cpp
  ${_r}/regress/sharding.cpp
  ${_r}/regress/merge.cpp
  ${_r}/regress/golden_confinement.cpp
  ${_r}/regress/run_reports.cpp)
set(VKPHONG_CLI_SOURCES
  ${_r}/cli/main.cpp
  ${_r}/cli/args.cpp
  ${_r}/cli/option_table.cpp
  ${_r}/cli/diagnostics.cpp
  ${_r}/cli/render_command.cpp
  ${_r}/cli/render_options.cpp
  ${_r}/cli/frame_sequence.cpp
  ${_r}/cli/output_format.cpp
  ${_r}/cli/auto_shading_choice.cpp
  ${_r}/cli/info_command.cpp
  ${_r}/cli/diff_command.cpp
  ${_r}/cli/regress_command.cpp
  ${_r}/cli/regress_device.cpp
  ${_r}/cli/regress_arguments.cpp
  ${_r}/cli/bench_command.cpp
  ${_r}/cli/version.cpp
  ${_r}/cli/completion.cpp)
