# Finds the SuiteSparse components loong uses (CHOLMOD, UMFPACK, KLU and their helpers) as
# installed by Debian's libsuitesparse-dev, which ships no CMake config of its own for them.
# Defines SuiteSparse::<component> imported targets and SuiteSparse_FOUND.
find_path(SuiteSparse_INCLUDE_DIR NAMES cholmod.h PATH_SUFFIXES suitesparse)
set(_ss_components suitesparseconfig amd colamd camd ccolamd btf cholmod umfpack klu)
set(SuiteSparse_FOUND TRUE)
foreach(_c IN LISTS _ss_components)
  find_library(SuiteSparse_${_c}_LIBRARY NAMES ${_c})
  if(NOT SuiteSparse_${_c}_LIBRARY)
    set(SuiteSparse_FOUND FALSE)
    list(APPEND _ss_missing ${_c})
  endif()
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse REQUIRED_VARS SuiteSparse_INCLUDE_DIR SuiteSparse_FOUND
                                  REASON_FAILURE_MESSAGE "missing: ${_ss_missing}")
if(SuiteSparse_FOUND)
  foreach(_c IN LISTS _ss_components)
    if(NOT TARGET SuiteSparse::${_c})
      add_library(SuiteSparse::${_c} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${_c} PROPERTIES IMPORTED_LOCATION ${SuiteSparse_${_c}_LIBRARY}
                            INTERFACE_INCLUDE_DIRECTORIES ${SuiteSparse_INCLUDE_DIR})
    endif()
  endforeach()
  set_property(TARGET SuiteSparse::cholmod APPEND PROPERTY INTERFACE_LINK_LIBRARIES
               SuiteSparse::amd SuiteSparse::colamd SuiteSparse::camd SuiteSparse::ccolamd SuiteSparse::suitesparseconfig)
  set_property(TARGET SuiteSparse::umfpack APPEND PROPERTY INTERFACE_LINK_LIBRARIES
               SuiteSparse::cholmod SuiteSparse::amd SuiteSparse::suitesparseconfig)
  set_property(TARGET SuiteSparse::klu APPEND PROPERTY INTERFACE_LINK_LIBRARIES
               SuiteSparse::amd SuiteSparse::colamd SuiteSparse::btf SuiteSparse::suitesparseconfig)
endif()
