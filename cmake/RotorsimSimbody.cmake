# Targets that include Simbody headers need -UNDEBUG: Debian built libSimTK*
# without NDEBUG and a Simbody header changes a class layout under NDEBUG, so a
# plain Release build segfaults in realizeTopology() (see shared DESIGN.md).
function(rotorsim_use_simbody target)
  target_link_libraries(${target} PRIVATE SimTKsimbody SimTKmath SimTKcommon)
  target_include_directories(${target} SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  target_compile_options(${target} PRIVATE -UNDEBUG)
endfunction()
