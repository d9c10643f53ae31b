# Poisson_mesh_merging: SuiteSparse's CHOLMOD and UMFPACK, for the package's own build and for the
# installed package's config file (installed next to it).
#
# pmm_add_suitesparse_target(WANTED [HINTS dir...]) defines the INTERFACE IMPORTED target
# Poisson_mesh_merging::SuiteSparse. When WANTED is true and cholmod.h, umfpack.h, libcholmod and
# libumfpack are found (cache variables PMM_SUITESPARSE_INCLUDE_DIR, PMM_CHOLMOD_LIBRARY,
# PMM_UMFPACK_LIBRARY, which can also be set by hand), it carries their include directory, the two
# libraries and the compile definition CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE, and
# PMM_USES_SUITESPARSE is set to ON in the caller's scope; otherwise the target is empty (Eigen's
# solvers are used) and PMM_USES_SUITESPARSE is OFF.
function(pmm_add_suitesparse_target wanted)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "HINTS")
  if(TARGET Poisson_mesh_merging::SuiteSparse) # defined by an earlier call in this directory
    get_target_property(defs Poisson_mesh_merging::SuiteSparse INTERFACE_COMPILE_DEFINITIONS)
    set(PMM_USES_SUITESPARSE OFF PARENT_SCOPE)
    if(defs)
      set(PMM_USES_SUITESPARSE ON PARENT_SCOPE)
    endif()
    return()
  endif()
  add_library(Poisson_mesh_merging::SuiteSparse INTERFACE IMPORTED)
  set(PMM_USES_SUITESPARSE OFF PARENT_SCOPE)
  if(NOT wanted)
    return()
  endif()
  find_path(PMM_SUITESPARSE_INCLUDE_DIR cholmod.h HINTS ${arg_HINTS} PATH_SUFFIXES suitesparse)
  find_library(PMM_CHOLMOD_LIBRARY cholmod HINTS ${arg_HINTS})
  find_library(PMM_UMFPACK_LIBRARY umfpack HINTS ${arg_HINTS})
  if(PMM_SUITESPARSE_INCLUDE_DIR AND EXISTS "${PMM_SUITESPARSE_INCLUDE_DIR}/umfpack.h"
     AND PMM_CHOLMOD_LIBRARY AND PMM_UMFPACK_LIBRARY)
    set_target_properties(Poisson_mesh_merging::SuiteSparse PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${PMM_SUITESPARSE_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "${PMM_UMFPACK_LIBRARY};${PMM_CHOLMOD_LIBRARY}"
      INTERFACE_COMPILE_DEFINITIONS CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE)
    set(PMM_USES_SUITESPARSE ON PARENT_SCOPE)
  endif()
endfunction()
