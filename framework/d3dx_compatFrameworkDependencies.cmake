# Installed beside d3dx_compatConfig.cmake: recreates PkgConfig::freetype2, which
# the static dx8_framework_core links (LINK_ONLY in the export).
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::freetype2)
  pkg_check_modules(freetype2 REQUIRED IMPORTED_TARGET GLOBAL freetype2)
endif()
