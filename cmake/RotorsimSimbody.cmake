# Which Simbody the build uses, and the NDEBUG mode its headers must be compiled in.
# A Simbody header changes a class layout under NDEBUG, so every target that includes Simbody must
# agree with the library's own build (a mismatch segfaults in realizeTopology()):
# - Debian's libsimbody is built without NDEBUG (index and dynamic_cast checks in every cache access):
#   targets get -UNDEBUG;
# - the Release library of scripts/build-simbody.sh (its prefix holds the stamp .rotorsim-simbody) is
#   built with NDEBUG: targets get -DNDEBUG.
# ROTORSIM_SIMBODY_NDEBUG overrides the detection for another source-built Simbody.
set(_rotorsim_sb_dir "${Simbody_DIR}")
set(_rotorsim_sb_release OFF)
foreach(_up RANGE 4)
  if(EXISTS "${_rotorsim_sb_dir}/.rotorsim-simbody")
    set(_rotorsim_sb_release ON)
    set(ROTORSIM_SIMBODY_PREFIX "${_rotorsim_sb_dir}")
  endif()
  get_filename_component(_rotorsim_sb_dir "${_rotorsim_sb_dir}" DIRECTORY)
endforeach()
if(DEFINED ROTORSIM_SIMBODY_NDEBUG)
  set(_rotorsim_sb_release ${ROTORSIM_SIMBODY_NDEBUG})
endif()
if(_rotorsim_sb_release)
  set(ROTORSIM_SIMBODY_NDEBUG_FLAG -DNDEBUG)
  message(STATUS "Simbody ${Simbody_VERSION}: Release build (NDEBUG) in ${Simbody_DIR}")
else()
  set(ROTORSIM_SIMBODY_NDEBUG_FLAG -UNDEBUG)
  message(STATUS "Simbody ${Simbody_VERSION}: built without NDEBUG (Debian's package) in ${Simbody_DIR}")
endif()
# installed binaries find a Simbody outside the system's library directories
if(NOT Simbody_LIB_DIR MATCHES "^/usr/lib")
  list(APPEND CMAKE_INSTALL_RPATH "${Simbody_LIB_DIR}")
endif()

function(rotorsim_use_simbody target)
  target_link_libraries(${target} PRIVATE SimTKsimbody SimTKmath SimTKcommon)
  target_include_directories(${target} SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  target_compile_options(${target} PRIVATE ${ROTORSIM_SIMBODY_NDEBUG_FLAG})
endfunction()
