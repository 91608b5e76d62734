# Install rules (cmake --install) and the Debian package (CPack, scripts/package).
# Layout: bin/, share/noodlepan/ (the data player/app/data_paths.cpp looks for beside bin/),
# share/doc/noodlepan/, share/man/man1/.
include(GNUInstallDirs)

set(NP_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/noodlepan)

install(TARGETS bake RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT bake)
if(NP_BUILD_PLAYER)
  install(TARGETS player RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT player)
endif()

# The player's default data: data_dir() / set, atlas and traces.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/set ${PROJECT_SOURCE_DIR}/data/atlas
        DESTINATION ${NP_DATA_INSTALL_DIR} COMPONENT player)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/traces DESTINATION ${NP_DATA_INSTALL_DIR} COMPONENT player
        FILES_MATCHING PATTERN "*.trace")

# Shipped scenes keep their layout: configs/sets/default.yaml names ../serving.yaml and ../motion/.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${NP_DATA_INSTALL_DIR}/configs COMPONENT bake
        FILES_MATCHING PATTERN "*.yaml" PATTERN "kiosk.yaml" EXCLUDE)

# In the source tree kiosk.yaml sits beside data/; installed, the traces sit beside configs/.
file(READ ${PROJECT_SOURCE_DIR}/configs/kiosk.yaml np_kiosk_yaml)
string(REPLACE "../data/" "../" np_kiosk_yaml "${np_kiosk_yaml}")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/kiosk.yaml CONTENT "${np_kiosk_yaml}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/kiosk.yaml)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kiosk.yaml DESTINATION ${NP_DATA_INSTALL_DIR}/configs COMPONENT player)

# A kiosk installs the player package alone, so the player's and the kiosk's docs go with it.
set(NP_PLAYER_DOCS player.md kiosk.md)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT bake)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT bake
        PATTERN player.md EXCLUDE PATTERN kiosk.md EXCLUDE)
list(TRANSFORM NP_PLAYER_DOCS PREPEND ${PROJECT_SOURCE_DIR}/docs/)
install(FILES ${NP_PLAYER_DOCS} DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT player)
install(FILES man/bake.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT bake)
if(NP_BUILD_PLAYER)
  install(FILES man/player.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT player)
  # The kiosk's system unit (docs/player.md, "Running as a service"); /usr/lib/systemd/system
  # under the package's /usr prefix, where Debian's merged /usr finds units.
  install(FILES systemd/noodlepan-player.service DESTINATION lib/systemd/system COMPONENT player)
endif()

if(NP_BUILD_TESTS AND NP_BUILD_PLAYER)
  add_test(NAME packaging.install
           COMMAND ${CMAKE_COMMAND} -E env EGL_PLATFORM=surfaceless
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(packaging.install PROPERTIES TIMEOUT 300)
  # The packages CPack makes of this tree, each unpacked into a fresh root and run from there.
  add_test(NAME packaging.deb
           COMMAND ${CMAKE_COMMAND} -E env EGL_PLATFORM=surfaceless CPACK=${CMAKE_CPACK_COMMAND}
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/test_deb.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(packaging.deb PROPERTIES TIMEOUT 300 RESOURCE_LOCK packaging)
  set_tests_properties(packaging.install PROPERTIES RESOURCE_LOCK packaging)
endif()

# ---- the Debian package: scripts/package runs cpack -G DEB on a release build ----
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME noodlepan)
set(CPACK_PACKAGE_VENDOR noodlepan)
# A site that ships its own build names itself here (cmake -DNP_PACKAGE_CONTACT=...).
set(NP_PACKAGE_CONTACT "noodlepan maintainers <noodlepan@localhost>"
    CACHE STRING "The Maintainer field of the Debian packages")
set(CPACK_PACKAGE_CONTACT "${NP_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Offline noodle simulation (bake) and a real-time noodle pan kiosk (player)")
set(CPACK_PACKAGE_DESCRIPTION
    "bake turns a YAML noodle scene into a simulated clip and a looping texture atlas; player plays the atlas on a pan tilted with a Wii Remote, a controller or the keyboard.")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION games)
# Depends comes from dpkg-shlibdeps on the installed binaries, not from a hand-written list.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The split (scripts/package --split): noodlepan-bake for build servers, noodlepan-player for kiosks.
set(CPACK_COMPONENTS_ALL bake player)
set(CPACK_COMPONENT_BAKE_DESCRIPTION "bake: scenes to clips and atlases, with the shipped scenes and the docs")
set(CPACK_COMPONENT_PLAYER_DESCRIPTION "player: the kiosk program with its default clip set and example config")
configure_file(cpack_options.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/cpack_options.cmake COPYONLY)
set(CPACK_PROJECT_CONFIG_FILE ${CMAKE_CURRENT_BINARY_DIR}/cpack_options.cmake)
include(CPack)
