# cpack -G DEB: one Debian package of everything `cmake --install` installs, under /usr. Its
# Depends line comes from dpkg-shlibdeps over the installed ELF files (the Debian packages whose
# shared libraries the binary links), not from a hand-written list. ./run.sh package builds it.
set(CPACK_PACKAGE_NAME officebot)
set(CPACK_PACKAGE_VENDOR "officebot")
set(CPACK_PACKAGE_CONTACT "officebot maintainers <officebot@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "headless experiment workstation for office delivery robots (Bullet, OSMesa, OpenCV, behaviour networks)")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)            # officebot_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)             # needs dpkg-dev and file (debian-packages-package.txt)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)      # it ships no shared library
# --gl egl loads libEGL.so.1 at run time (render/src/context.cpp): not linked, so not in Depends;
# without these the OSMesa default works and --gl egl says what is missing.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libegl1, libegl-mesa0, libgl1-mesa-dri")
set(CPACK_STRIP_FILES ON)
include(CPack)
