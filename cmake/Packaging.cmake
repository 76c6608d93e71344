# What `cmake --install build --prefix P` installs, and the Debian package (`cpack -G DEB`, or
# `make package`) made of the same files. The layout is cmake/InstallLayout.cmake's.
#   P/bin/nsc                       the executable
#   P/lib/nsc/nsc_oiio.so           the OpenImageIO module (loaded on demand)
#   P/lib/nsc/nsc_osd.so            the OpenSubdiv module (loaded by nsc validate)
#   P/lib/nsc/nsc_cad.so            the OpenCASCADE module (loaded by nsc import)
#   P/lib/nsc/nsc_exr.so            the OpenEXR module (loaded on the first .exr write)
#   P/share/nsc/stdlib/*.inc        the model library, found by nsc beside itself (no -I)
#   P/share/man/man1/nsc.1.gz       the manual page
#   P/share/doc/nsc/                README, docs/, example scenes
install(TARGETS nsc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS nsc_oiio nsc_osd nsc_exr LIBRARY DESTINATION ${NSC_INSTALL_MODULEDIR})
if(TARGET nsc_cad)
  install(TARGETS nsc_cad LIBRARY DESTINATION ${NSC_INSTALL_MODULEDIR})
endif()
install(DIRECTORY ${NSC_ROOT}/stdlib/ DESTINATION ${NSC_INSTALL_STDLIBDIR}
        FILES_MATCHING PATTERN "*.inc" PATTERN "tests" EXCLUDE PATTERN "tools" EXCLUDE)

# Debian wants manual pages compressed with -n (no name or time stamp: the same bytes every
# build); man reads them either way.
set(NSC_MAN_PAGE ${CMAKE_BINARY_DIR}/nsc.1.gz)
add_custom_command(OUTPUT ${NSC_MAN_PAGE}
                   COMMAND gzip -9nc ${NSC_ROOT}/docs/nsc.1 > ${NSC_MAN_PAGE}
                   DEPENDS ${NSC_ROOT}/docs/nsc.1 VERBATIM)
add_custom_target(nsc_man_page ALL DEPENDS ${NSC_MAN_PAGE})
install(FILES ${NSC_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

install(FILES ${NSC_ROOT}/README.md ${NSC_ROOT}/tests/data/teaset/SOURCE.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${NSC_ROOT}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        PATTERN "nsc.1" EXCLUDE)
install(DIRECTORY ${NSC_ROOT}/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME nsc)
set(CPACK_PACKAGE_VENDOR "nsc developers")
set(CPACK_PACKAGE_CONTACT "nsc developers <nsc@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "POV-Ray-style scene language and exact NURBS ray tracer")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "nsc reads scenes in POV-Ray 3.7's scene description language plus nurbs_patch and\n\
ray traces NURBS surfaces exactly: a per-camera seed map rasterised with OSMesa gives\n\
each pixel a surface and a starting (u,v), refined by Newton iteration. It ships a model\n\
library (NURBS builders, the Newell teapot and teacup) and golden-image regression tests.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # nsc_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
# The libraries nsc and its module link come from dpkg-shlibdeps (OpenEXR, zlib, OpenSubdiv,
# OpenImageIO for the module, the C++ runtime). libOSMesa is dlopen()ed by the seed map, so no
# ELF file names it: it is listed here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6 (>= 22)")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "povray")
include(CPack)
