cmake_minimum_required(VERSION 3.16)
project(rotorsim VERSION 0.1.0 LANGUAGES CXX)

# C++17: Simbody 3.7's headers do not compile as C++20.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# the shared library exports only its API (rotorsim/*.h, rotorsim/plugin/*.h: ROTORSIM_API): a host
# that links its own Simbody or Eigen does not see ours
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
# installed binaries find the installed library
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")

option(ROTORSIM_BUILD_TESTS "Build the test suite" ON)

find_package(Simbody 3.7 REQUIRED CONFIG)
include(cmake/RotorsimSimbody.cmake) # which Simbody (Debian's, or the Release one of scripts/build-simbody.sh)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)


# --- aero/: plain C++ on Eigen, knows no Simbody ---------------------------
add_library(rotorsim_aero OBJECT
  aero/Atmosphere.cpp
  aero/Airfoil.cpp
  aero/BladeElement.cpp
  aero/Inflow.cpp
  aero/BodyAero.cpp
  aero/Turbulence.cpp
  aero/BaileyRotor.cpp
)
target_include_directories(rotorsim_aero PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rotorsim_aero PUBLIC Eigen3::Eigen)

# --- model reading: knows neither Simbody nor aero/ ----------------------------
# the extension API's generated ABI record (installed with the plugin headers)
configure_file(cmake/Abi.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/rotorsim/plugin/Abi.h @ONLY)

add_library(rotorsim_model OBJECT
  src/model/Units.cpp
  src/model/Xml.cpp
  src/model/XmlReader.cpp
  src/model/XmlAeroReader.cpp
  src/model/RotorExpansion.cpp
  src/model/ModelCheck.cpp
  src/model/Table.cpp
  src/systems/FlightControls.cpp
  src/systems/PistonEngine.cpp
  src/framework/Registry.cpp
  src/framework/PluginLoader.cpp
)
target_include_directories(rotorsim_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(rotorsim_model PRIVATE tinyxml2::tinyxml2)

# --- flight test: manoeuvre scripts, the math pilot, frequency responses (src/flighttest/,
# docs/scripts.md). Plain C++ on the public API; FFTW3 does the FFTs (found with pkg-config) ---------
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
set(ROTORSIM_FLIGHTTEST
  src/flighttest/ScriptReader.cpp
  src/flighttest/ScriptInputsReader.cpp
  src/flighttest/ScriptCheck.cpp
  src/flighttest/InputShapes.cpp
  src/flighttest/Drive.cpp
  src/flighttest/EventTrigger.cpp
  src/flighttest/MathPilot.cpp
  src/flighttest/Criteria.cpp
  src/flighttest/RunRecorder.cpp
  src/flighttest/ScriptRunner.cpp
  src/flighttest/Welch.cpp
  src/flighttest/TimeHistory.cpp
  src/flighttest/LinearModel.cpp
  src/flighttest/Flight.cpp
  src/flighttest/Trim.cpp
  src/flighttest/TrimSetup.cpp
  src/flighttest/TrimEngine.cpp
  src/flighttest/Linearize.cpp
)
add_library(rotorsim_flighttest OBJECT ${ROTORSIM_FLIGHTTEST})
target_include_directories(rotorsim_flighttest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(rotorsim_flighttest PRIVATE tinyxml2::tinyxml2 nlohmann_json::nlohmann_json Eigen3::Eigen PkgConfig::FFTW3)

# --- assembly + simulation: the only layer that includes Simbody -----------
# the built-in component kinds: one file each, registered in BuiltinKinds.cpp
set(ROTORSIM_COMPONENTS
  src/components/BuiltinKinds.cpp
  src/components/ModelSettings.cpp
  src/components/Atmosphere.cpp
  src/components/Gravity.cpp
  src/components/Structure.cpp
  src/components/HingeSprings.cpp
  src/components/ShaftDrives.cpp
  src/components/GearedDrive.cpp
  src/components/TurboshaftDrive.cpp
  src/components/PistonDrive.cpp
  src/components/BladeElementRotor.cpp
  src/components/BladeElementRotorPass.cpp
  src/components/inflow/NoInflow.cpp
  src/components/inflow/UniformInflow.cpp
  src/components/inflow/ManglerSquireInflow.cpp
  src/components/inflow/PittPetersInflow.cpp
  src/components/inflow/AnnulusInflow.cpp
  src/components/BaileyRotor.cpp
  src/components/AirframeSurface.cpp
  src/components/GroundContact.cpp
  src/components/FlightControlsComponent.cpp
  src/components/Swashplate.cpp
  src/components/Stabilator.cpp
  src/components/MassChange.cpp
)
add_library(rotorsim SHARED
  src/framework/ComponentSubsystem.cpp
  src/framework/PropertyTree.cpp
  src/framework/Component.cpp
  src/sim/Assembly.cpp
  src/sim/Simulation.cpp
  src/sim/SimulationHost.cpp
  src/sim/SnapshotIO.cpp
  src/sim/Integrators.cpp
  src/sim/Recorder.cpp
  src/sim/RotorTest.cpp
  src/sim/RootHold.cpp
  src/sim/HostLoads.cpp
  src/sim/RealTime.cpp
  src/capi/CApi.cpp
  src/scenario/Liftoff.cpp
  ${ROTORSIM_COMPONENTS}
  $<TARGET_OBJECTS:rotorsim_model>
  $<TARGET_OBJECTS:rotorsim_aero>
  $<TARGET_OBJECTS:rotorsim_flighttest>
)
rotorsim_use_simbody(rotorsim)
# Simbody.h costs about 4 s per translation unit: one precompiled header for the layer that includes it
target_precompile_headers(rotorsim PRIVATE <Simbody.h>)
target_include_directories(rotorsim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(rotorsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotorsim PRIVATE tinyxml2::tinyxml2 Eigen3::Eigen PkgConfig::FFTW3 ${CMAKE_DL_LIBS})

# --- the extension API: plugins include rotorsim/plugin/*.h (Simbody) and link this --------
add_library(rotorsim_plugin INTERFACE)
target_link_libraries(rotorsim_plugin INTERFACE rotorsim SimTKsimbody SimTKmath SimTKcommon)
target_include_directories(rotorsim_plugin SYSTEM INTERFACE ${Simbody_INCLUDE_DIR})
# a plugin compiles Simbody's headers in the library's own NDEBUG mode (cmake/RotorsimSimbody.cmake)
target_compile_options(rotorsim_plugin INTERFACE ${ROTORSIM_SIMBODY_NDEBUG_FLAG})
target_compile_features(rotorsim_plugin INTERFACE cxx_std_17)
set_target_properties(rotorsim_plugin PROPERTIES EXPORT_NAME plugin)
add_library(rotorsim::plugin ALIAS rotorsim_plugin)
set_target_properties(rotorsim PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
add_library(rotorsim::rotorsim ALIAS rotorsim)

# --- adapters (docs/adapters.md): shared memory, console, FlightGear output. Plain C++ on the public
# API and the registry, kept out of the core dynamics: the CLI links them and registers their kinds ---
find_package(Threads REQUIRED)
add_library(rotorsim_adapters STATIC
  src/adapters/AdapterKinds.cpp
  src/adapters/AdapterSet.cpp
  src/adapters/SharedMemory.cpp
  src/adapters/Console.cpp
  src/adapters/FlightGear.cpp
  src/adapters/Geodetic.cpp
)
target_include_directories(rotorsim_adapters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rotorsim_adapters PUBLIC rotorsim Threads::Threads)

# --- CLI: uses only the public API -----------------------------------------
# batch studies (src/batch/, docs/batch.md): the case tables and the generator are plain C++ (the tests
# link them too); the batch is spread over MPI ranks when MPI is found, else it runs serially
add_library(rotorsim_batch STATIC src/batch/Csv.cpp src/batch/BatchGen.cpp)
target_include_directories(rotorsim_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rotorsim_batch PRIVATE rotorsim nlohmann_json::nlohmann_json)
enable_language(C) # FindMPI looks for the C bindings with the C compiler
find_package(MPI COMPONENTS C)
add_executable(rotorsim_cli src/cli/main.cpp src/cli/FlightTestCommands.cpp src/cli/FreqrespCommand.cpp src/cli/TrimCommands.cpp
  src/cli/RealTimeRun.cpp src/cli/BatchCommands.cpp src/batch/CaseTable.cpp src/batch/CaseRun.cpp src/batch/Journal.cpp src/batch/Parallel.cpp)
set_target_properties(rotorsim_cli PROPERTIES OUTPUT_NAME rotorsim)
target_link_libraries(rotorsim_cli PRIVATE rotorsim rotorsim_adapters rotorsim_batch CLI11::CLI11 nlohmann_json::nlohmann_json)
if(MPI_C_FOUND)
  target_link_libraries(rotorsim_cli PRIVATE MPI::MPI_C)
  # the C API only: mpi.h would pull in the deprecated C++ bindings otherwise
  set_source_files_properties(src/batch/Parallel.cpp PROPERTIES COMPILE_DEFINITIONS "ROTORSIM_HAVE_MPI;OMPI_SKIP_MPICXX;MPICH_SKIP_MPICXX")
  message(STATUS "rotorsim batch: MPI ${MPI_C_VERSION} (mpirun -np N rotorsim batch ...)")
else()
  message(STATUS "rotorsim batch: no MPI found, batches run serially")
endif()
# the trim sweep's plot script (an installed rotorsim finds it in share/rotorsim/scripts; ROTORSIM_SCRIPTS overrides)
target_compile_definitions(rotorsim_cli PRIVATE ROTORSIM_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scripts")

# --- FMI 2.0 co-simulation FMU (docs/embedding.md): target fmu, build/rotorsim.fmu ------------------
# binaries/linux64/rotorsim.so finds librotorsim beside it through its $ORIGIN rpath; the models are
# its resources; modelDescription.xml is written from the FMU's variable table (fmu/FmuVariables.cpp).
add_library(rotorsim_fmu MODULE fmu/RotorsimFmu.cpp fmu/FmuVariables.cpp)
set_target_properties(rotorsim_fmu PROPERTIES PREFIX "" OUTPUT_NAME rotorsim
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fmu/binaries/linux64
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN" BUILD_WITH_INSTALL_RPATH ON)
target_link_libraries(rotorsim_fmu PRIVATE rotorsim)
target_link_options(rotorsim_fmu PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmu/exports.map)
set_property(TARGET rotorsim_fmu APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fmu/exports.map)
add_executable(describe_fmu fmu/DescribeFmu.cpp fmu/FmuVariables.cpp)
target_link_libraries(describe_fmu PRIVATE rotorsim)
file(GLOB ROTORSIM_MODEL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/rotorsim.fmu
  COMMAND describe_fmu ${CMAKE_CURRENT_SOURCE_DIR}/models/uh60a.xml fmu/modelDescription.xml
  COMMAND ${CMAKE_COMMAND} -E rm -rf fmu/resources
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/models fmu/resources/models
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_SONAME_FILE:rotorsim> fmu/binaries/linux64/
  COMMAND ${CMAKE_COMMAND} -E chdir fmu ${CMAKE_COMMAND} -E tar cf ../rotorsim.fmu --format=zip modelDescription.xml binaries resources
  DEPENDS rotorsim_fmu describe_fmu rotorsim ${ROTORSIM_MODEL_FILES}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Packing rotorsim.fmu")
add_custom_target(fmu ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/rotorsim.fmu)

if(ROTORSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- libFuzzer targets (clang only; scripts/fuzz.sh, docs/reliability.md): the model reader from a
# string, the CSV table reader, the unit parser. The fuzz build reads no plugins. ---------------
option(ROTORSIM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang and -fsanitize=fuzzer-no-link in the flags)" OFF)
if(ROTORSIM_FUZZ)
  target_compile_definitions(rotorsim_model PRIVATE ROTORSIM_FUZZING)
  add_subdirectory(fuzz)
endif()

# --- micro-benchmarks (Google Benchmark), not part of the suite: bench/ and docs/performance.md ---
find_package(benchmark CONFIG QUIET)
if(benchmark_FOUND)
  add_executable(bench_properties bench/bench_properties.cpp)
  target_link_libraries(bench_properties PRIVATE rotorsim benchmark::benchmark)
  target_compile_definitions(bench_properties PRIVATE ROTORSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# --- install: find_package(rotorsim) gives rotorsim::rotorsim ----------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS rotorsim rotorsim_plugin EXPORT rotorsimTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS rotorsim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/rotorsim DESTINATION include FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/rotorsim/plugin/Abi.h DESTINATION include/rotorsim/plugin)
install(EXPORT rotorsimTargets NAMESPACE rotorsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotorsim)
configure_package_config_file(cmake/rotorsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rotorsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotorsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rotorsimConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rotorsimConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/rotorsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotorsim)
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rotorsim/models)
