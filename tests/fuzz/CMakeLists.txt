# The loader under libFuzzer, ASan and UBSan: a separate configuration, built
# with clang (Debian's clang-14 + libclang-rt-14-dev), never part of the normal
# build. tools/fuzz.sh configures it into build-fuzz/ and runs it.
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.22)
project(vkphong_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzzer needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(glm CONFIG REQUIRED)

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The loader alone (no Vulkan): scene, glTF and tinygltf.
include(${ROOT}/cmake/loader_dependencies.cmake)
include(${ROOT}/renderer/sources.cmake)
add_library(loader_fuzz_core STATIC ${VKPHONG_LOADER_SOURCES})
target_include_directories(loader_fuzz_core PUBLIC ${ROOT}/renderer ${ROOT})
target_include_directories(loader_fuzz_core SYSTEM PUBLIC /usr/include/stb)
target_compile_definitions(loader_fuzz_core PUBLIC VKPHONG_VERSION="fuzz" ${VKPHONG_LOADER_DEFINITIONS})
target_compile_options(loader_fuzz_core PUBLIC ${SANITIZE} -fsanitize=fuzzer-no-link)
target_link_options(loader_fuzz_core PUBLIC ${SANITIZE})
target_link_libraries(loader_fuzz_core PUBLIC glm::glm ${VKPHONG_LOADER_LIBRARIES})

add_executable(loader_fuzzer loader_fuzzer.cpp)
target_link_libraries(loader_fuzzer PRIVATE loader_fuzz_core)
target_link_options(loader_fuzzer PRIVATE -fsanitize=fuzzer)

# The image decoders alone.
add_executable(image_fuzzer image_fuzzer.cpp)
target_link_libraries(image_fuzzer PRIVATE loader_fuzz_core)
target_link_options(image_fuzzer PRIVATE -fsanitize=fuzzer)

# The generated seeds (PNG/JPEG/WebP corner cases, glTF carrying them, Draco,
# meshopt), written with the real encoders by tools/fuzz.sh at run time.
find_package(nlohmann_json REQUIRED)
add_executable(make_seeds make_seeds.cpp ${ROOT}/tests/encoded_fixtures.cpp ${ROOT}/tests/gltf_bytes.cpp)
target_include_directories(make_seeds PRIVATE ${ROOT}/tests)
target_link_libraries(make_seeds PRIVATE loader_fuzz_core nlohmann_json::nlohmann_json)
