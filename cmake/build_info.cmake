# The git commit vkphong was built from, for `vkphong --version`: written at
# every build (not only at configure time, so a commit after configuring is
# seen) into build_info.h, which is rewritten only when its text changes, so an
# unchanged commit recompiles nothing. A source tree that is not a git checkout
# (a release tarball; or a tarball unpacked inside some other repository) says
# so; -DVKPHONG_GIT_COMMIT=... names the commit for such builds.
set(VKPHONG_GIT_COMMIT "" CACHE STRING "the commit --version names when the source is not a git checkout")
find_program(GIT_EXECUTABLE git)
set(VKPHONG_BUILD_INFO_H ${CMAKE_BINARY_DIR}/generated/build_info.h)
add_custom_target(vkphong_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${VKPHONG_BUILD_INFO_H}
          -DGIT=${GIT_EXECUTABLE} -DOVERRIDE=${VKPHONG_GIT_COMMIT} -P ${CMAKE_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${VKPHONG_BUILD_INFO_H}
  COMMENT "vkphong: git commit for --version"
  VERBATIM)
add_dependencies(vkphong vkphong_build_info)
target_include_directories(vkphong PRIVATE ${CMAKE_BINARY_DIR}/generated)
