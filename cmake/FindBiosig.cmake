# Finds libbiosig (Debian: libbiosig-dev), which ships neither a CMake config nor a target.
# Defines the imported target Biosig::biosig.
find_path(Biosig_INCLUDE_DIR NAMES biosig.h)
find_library(Biosig_LIBRARY NAMES biosig)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Biosig REQUIRED_VARS Biosig_LIBRARY Biosig_INCLUDE_DIR)
if(Biosig_FOUND AND NOT TARGET Biosig::biosig)
  add_library(Biosig::biosig UNKNOWN IMPORTED)
  set_target_properties(Biosig::biosig PROPERTIES
    IMPORTED_LOCATION "${Biosig_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Biosig_INCLUDE_DIR}")
endif()
mark_as_advanced(Biosig_INCLUDE_DIR Biosig_LIBRARY)
