# cmake --install and cpack -G DEB: the executable (its SPIR-V is embedded, so
# it reads nothing from the source or build tree), the shipped scenes, the docs,
# a man page and the bash completion, in Debian's places under the prefix.
# The man page and the completion are made by the built binary from its option
# tables, the rows its parser reads (--help, --completion bash; targets
# vkphong_man, vkphong_completion; part of `all`), so they describe exactly what
# it accepts.
include(GNUInstallDirs)
# cmake --install and cpack install what was built and build nothing first:
# a package or install run (tests/install_test.sh among the other tests) must
# never relink the binary another test is running. Build first (tools/build.sh).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

install(TARGETS vkphong RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES scenes/default.gltf scenes/shading_compare.gltf scenes/lambert.gltf scenes/every_term.gltf
              scenes/README.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/vkphong/scenes)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "bench-data" EXCLUDE)

# Bash completion (Debian: share/bash-completion/completions/<command>, loaded on demand).
set(VKPHONG_COMPLETION ${CMAKE_BINARY_DIR}/vkphong.bash-completion)
add_custom_command(OUTPUT ${VKPHONG_COMPLETION}
  COMMAND $<TARGET_FILE:vkphong> --completion bash > ${VKPHONG_COMPLETION}
  DEPENDS vkphong
  COMMENT "vkphong: bash completion from the option tables")
add_custom_target(vkphong_completion ALL DEPENDS ${VKPHONG_COMPLETION})
install(FILES ${VKPHONG_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME vkphong)

# The man page, by Debian's help2man from `vkphong --help` plus every
# subcommand's --help (cmake/man_commands.cmake), gzipped as Debian ships them.
find_program(HELP2MAN help2man)
find_program(GZIP gzip)
if(HELP2MAN AND GZIP)
  set(VKPHONG_MAN_INCLUDE ${CMAKE_BINARY_DIR}/man/commands.h2m)
  set(VKPHONG_MAN ${CMAKE_BINARY_DIR}/man/vkphong.1)
  add_custom_command(OUTPUT ${VKPHONG_MAN}.gz
    COMMAND ${CMAKE_COMMAND} -DVKPHONG=$<TARGET_FILE:vkphong> -DOUT=${VKPHONG_MAN_INCLUDE}
            -P ${CMAKE_SOURCE_DIR}/cmake/man_commands.cmake
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --version-string=${PROJECT_VERSION}
            --name=render\ glTF\ scenes\ with\ the\ Phong\ model\ on\ Vulkan\ to\ OpenEXR
            --include=${VKPHONG_MAN_INCLUDE} --output=${VKPHONG_MAN} $<TARGET_FILE:vkphong>
    COMMAND ${GZIP} -9nf ${VKPHONG_MAN}
    DEPENDS vkphong ${CMAKE_SOURCE_DIR}/cmake/man_commands.cmake
    COMMENT "vkphong: man page (help2man)"
    VERBATIM)
  add_custom_target(vkphong_man ALL DEPENDS ${VKPHONG_MAN}.gz)
  install(FILES ${VKPHONG_MAN}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "vkphong: no man page (help2man not found: tools/setup.sh package)")
endif()

# cpack -G DEB (in the build folder): vkphong_<version>_<arch>.deb for /usr.
# Depends: the shared libraries the executable links, as Debian package names
# (dpkg-shlibdeps), and a Vulkan driver, which the loader opens at run time so
# no link shows it (the alternatives libvulkan1 itself recommends).
set(CPACK_PACKAGE_NAME vkphong)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "renders glTF scenes with the Phong illumination model on Vulkan, headless, to OpenEXR")
set(CPACK_PACKAGE_DESCRIPTION "vkphong draws glTF 2.0 scenes with flat, Gouraud, Phong and three intermediate
shading models on Vulkan (Mesa's lavapipe by default), and writes linear OpenEXR
images; it compares images as idiff does, runs image-regression manifests with
JUnit and HTML reports, and benchmarks the shading models.")
set(CPACK_PACKAGE_CONTACT "vkphong maintainers <vkphong@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "mesa-vulkan-drivers | vulkan-icd")
include(CPack)
