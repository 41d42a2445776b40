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
# installed binaries find the installed library
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")

option(ROTORSIM_BUILD_TESTS "Build the test suite" ON)

find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)

include(cmake/RotorsimSimbody.cmake)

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
target_include_directories(rotorsim_aero PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotorsim_aero PUBLIC Eigen3::Eigen)

# --- model reading: knows neither Simbody nor aero/ ----------------------------
add_library(rotorsim_model OBJECT
  src/model/Units.cpp
  src/model/XmlReader.cpp
  src/model/XmlAeroReader.cpp
  src/model/RotorExpansion.cpp
  src/model/ModelCheck.cpp
  src/model/Table.cpp
  src/systems/FlightControls.cpp
)
target_include_directories(rotorsim_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rotorsim_model PRIVATE tinyxml2::tinyxml2)

# --- assembly + simulation: the only layer that includes Simbody -----------
add_library(rotorsim SHARED
  src/sim/Assembly.cpp
  src/sim/HingeForces.cpp
  src/sim/Simulation.cpp
  src/sim/Integrators.cpp
  src/sim/Recorder.cpp
  src/sim/RotorAero.cpp
  src/sim/RotorTest.cpp
  src/sim/AirframeAero.cpp
  src/sim/Engines.cpp
  src/sim/FlightControlsAdapter.cpp
  src/sim/BaileyRotorAdapter.cpp
  src/scenario/Liftoff.cpp
  $<TARGET_OBJECTS:rotorsim_model>
  $<TARGET_OBJECTS:rotorsim_aero>
)
rotorsim_use_simbody(rotorsim)
target_include_directories(rotorsim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:include>)
target_include_directories(rotorsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotorsim PRIVATE tinyxml2::tinyxml2 Eigen3::Eigen)
set_target_properties(rotorsim PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
add_library(rotorsim::rotorsim ALIAS rotorsim)

# --- CLI: uses only the public API -----------------------------------------
add_executable(rotorsim_cli src/cli/main.cpp)
set_target_properties(rotorsim_cli PROPERTIES OUTPUT_NAME rotorsim)
target_link_libraries(rotorsim_cli PRIVATE rotorsim CLI11::CLI11 nlohmann_json::nlohmann_json)

if(ROTORSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- install: find_package(rotorsim) gives rotorsim::rotorsim ----------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS rotorsim EXPORT rotorsimTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS rotorsim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/rotorsim DESTINATION include FILES_MATCHING PATTERN "*.h")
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
