# Installation in the GNUInstallDirs layout, the man pages, the systemd unit and the Debian package
# (CPack). The programs find what is installed here from their own location
# (src/config/paths.h), so any prefix works and an installed tree may be moved. Directories are
# installed whole, so what is added to data/, procedures/, docs/ or the console page is installed
# without a change here; the programs are installed by src/app/CMakeLists.txt, every one.

install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/ DESTINATION ${ARTSS_SHARE_DIR}/data)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/procedures/ DESTINATION ${ARTSS_SHARE_DIR}/procedures
        OPTIONAL)
# The console page as `make web` builds it (source maps stay behind: 3 MB that no user needs).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/web/dist/ DESTINATION ${ARTSS_SHARE_DIR}/web OPTIONAL
        PATTERN "*.map" EXCLUDE)
install(CODE "if(NOT EXISTS \"${CMAKE_SOURCE_DIR}/web/dist/index.html\")
  message(WARNING \"the console page is not built (run make web): installed without it\")
endif()")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
        PATTERN man EXCLUDE)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/LICENSE ${CMAKE_SOURCE_DIR}/NOTICE
              debian/copyright
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Man pages: docs/man/NAME.SECTION.md (Markdown, readable as it is) rendered by lowdown, every one
# found there. tests/install checks that each one covers every option its program's --help lists.
find_program(LOWDOWN lowdown)
if(NOT LOWDOWN)
  message(FATAL_ERROR "lowdown (Debian package lowdown) missing: cannot build the man pages")
endif()
file(GLOB _man_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/man/*.md)
set(_man_pages)
foreach(_src ${_man_sources})
  get_filename_component(_page ${_src} NAME_WLE) # artss.1
  string(REGEX MATCH "[1-9]$" _sec "${_page}")
  string(REGEX REPLACE "\\.[1-9]$" "" _title "${_page}")
  set(_out ${CMAKE_BINARY_DIR}/man/man${_sec}/${_page})
  add_custom_command(
    OUTPUT ${_out} ${_out}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man/man${_sec}
    COMMAND ${LOWDOWN} -s -Tman --out-no-smarty -M title=${_title} -M section=${_sec}
            -M "source=ARTSS ${PROJECT_VERSION}" -M "volume=ARTSS Manual" -o ${_out} ${_src}
    COMMAND gzip -9 -n -f -k ${_out}
    DEPENDS ${_src}
    COMMENT "Man page ${_page}"
    VERBATIM)
  list(APPEND _man_pages ${_out})
  install(FILES ${_out}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man${_sec})
endforeach()
add_custom_target(man ALL DEPENDS ${_man_pages})

# The service, with ExecStart at the prefix it is installed under (known only then), and the
# system user it runs as.
install(CODE "set(ARTSS_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
set(_unit \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/system/artss@.service\")
message(STATUS \"Installing: \${_unit}\")
configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/artss@.service.in\" \"\${_unit}\" @ONLY)")
install(FILES artss.sysusers DESTINATION lib/sysusers.d RENAME artss.conf)

# The Debian package: `make package` (cpack -G DEB in the build tree) gives
# artss_VERSION-1_ARCH.deb; its dependencies come from the programs' shared libraries.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME artss)
set(CPACK_PACKAGE_VENDOR "ARTSS engineers")
set(CPACK_PACKAGE_CONTACT "ARTSS engineers <eng@artss.dev>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "real-time satellite operations simulator")
set(CPACK_PACKAGE_DESCRIPTION
    "ARTSS simulates a geostationary communications satellite in real time so that a satellite
control centre can test its ground facilities, validate flight procedures, and train operators:
CCSDS telemetry and telecommands, a control language with its commander (artss-cli), a web
console, batch procedure runs and a systemd service (artss@SCENARIO).
Licence: Apache-2.0; the artss-cli binary links GNU readline and is distributed under
GPL-3.0-or-later terms (see /usr/share/doc/artss/copyright).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES TRUE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "systemd")
# xmllint validates an XTCE export against the schema in share/artss/data/xtce.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libxml2-utils")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_SOURCE_DIR}/debian/postinst
                                       ${CMAKE_CURRENT_SOURCE_DIR}/debian/prerm
                                       ${CMAKE_CURRENT_SOURCE_DIR}/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
include(CPack)
