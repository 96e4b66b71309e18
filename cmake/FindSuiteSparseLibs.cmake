# SuiteSparse ships neither pkg-config nor CMake files on Debian 12. Defines the imported targets
# SuiteSparse::cholmod, SuiteSparse::umfpack, SuiteSparse::spqr and SuiteSparse::amd.
find_path(SuiteSparseLibs_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(SuiteSparseLibs_CHOLMOD cholmod)
find_library(SuiteSparseLibs_UMFPACK umfpack)
find_library(SuiteSparseLibs_SPQR spqr)
find_library(SuiteSparseLibs_AMD amd)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparseLibs REQUIRED_VARS SuiteSparseLibs_INCLUDE_DIR
  SuiteSparseLibs_CHOLMOD SuiteSparseLibs_UMFPACK SuiteSparseLibs_SPQR SuiteSparseLibs_AMD)
if(SuiteSparseLibs_FOUND)
  foreach(lib cholmod umfpack spqr amd)
    string(TOUPPER ${lib} LIB)
    if(NOT TARGET SuiteSparse::${lib})
      add_library(SuiteSparse::${lib} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${lib} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparseLibs_${LIB}}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparseLibs_INCLUDE_DIR}")
    endif()
  endforeach()
  set_property(TARGET SuiteSparse::spqr APPEND PROPERTY INTERFACE_LINK_LIBRARIES SuiteSparse::cholmod)
endif()
