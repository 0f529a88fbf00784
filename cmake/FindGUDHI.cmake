# FindGUDHI — GUDHI is header-only and ships no CMake config on Debian (libgudhi-dev): find its headers
# and make an INTERFACE target GUDHI::GUDHI (it needs Boost's headers, linked by the user).
find_path(GUDHI_INCLUDE_DIR gudhi/Simplex_tree.h)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(GUDHI REQUIRED_VARS GUDHI_INCLUDE_DIR)
if(GUDHI_FOUND AND NOT TARGET GUDHI::GUDHI)
  add_library(GUDHI::GUDHI INTERFACE IMPORTED)
  set_target_properties(GUDHI::GUDHI PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${GUDHI_INCLUDE_DIR}")
endif()
mark_as_advanced(GUDHI_INCLUDE_DIR)
