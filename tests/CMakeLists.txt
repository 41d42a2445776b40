find_package(GTest REQUIRED)
include(GoogleTest)

set(ROTORSIM_TESTS
  test_units
  test_model_reader
  test_malformed
  test_flap_lag_frequency
  test_beam_frequency
  test_energy
  test_models
  test_tip_loss
  test_swashplate
  test_cli
  test_atmosphere
  test_hinge_forces
  test_rotor_closed_form
  test_inflow
  test_airfoil
  test_ground
  test_body_aero
  test_turbulence
  test_engine
  test_flight_controls
  test_tail_rotor
  test_power_balance
  test_liftoff
  test_bailey_rotor
  test_plugins
  test_registry
  test_piston_engine
  test_piston_drive
  test_docs
  test_properties
  test_engine_lapse
  test_stabilator
  test_scripts
  test_freqresp
  test_heave
  test_trim
  test_sweep
  test_adapters
  test_batch
  test_threads
  test_reliability
  test_multirate
)
# tests that fly the 2-DOF example plugin's model: the plugin from the tree's plugin directory
set(ROTORSIM_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
set(ROTORSIM_PLUGIN_TESTS test_scripts test_freqresp test_adapters)

# the plain-C++ models the tests check alone (aero/, src/systems/): the shared library does not export
# them, so the tests link their own copy
add_library(rotorsim_test_internals STATIC $<TARGET_OBJECTS:rotorsim_aero>
  ${PROJECT_SOURCE_DIR}/src/systems/FlightControls.cpp ${PROJECT_SOURCE_DIR}/src/systems/PistonEngine.cpp)
target_include_directories(rotorsim_test_internals PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotorsim_test_internals PUBLIC Eigen3::Eigen)
foreach(t ${ROTORSIM_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE rotorsim_test_internals rotorsim GTest::gtest GTest::gtest_main Eigen3::Eigen)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${t} PRIVATE
    ROTORSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROTORSIM_CLI="$<TARGET_FILE:rotorsim_cli>")
  if(t IN_LIST ROTORSIM_PLUGIN_TESTS)
    target_compile_definitions(${t} PRIVATE ROTORSIM_TEST_PLUGIN_DIR="${ROTORSIM_TEST_PLUGIN_DIR}")
    gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "ROTORSIM_PLUGIN_PATH=${ROTORSIM_TEST_PLUGIN_DIR}")
  else()
    gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# two Simulations in two std::threads (docs/reliability.md: the ThreadSanitizer run)
find_package(Threads REQUIRED)
target_link_libraries(test_threads PRIVATE Threads::Threads)

# --- extensions: the example plugins (examples/plugins) built in the tree as well, with their
# checks, and plugins that must be refused (tests/plugins) ------------------------------------
function(rotorsim_test_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE rotorsim_plugin)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ROTORSIM_TEST_PLUGIN_DIR})
endfunction()
rotorsim_test_plugin(two_dof_roll_lat ${PROJECT_SOURCE_DIR}/examples/plugins/two_dof/TwoDofRollLat.cpp)
rotorsim_test_plugin(blade_damage ${PROJECT_SOURCE_DIR}/examples/plugins/blade_damage/BladeDamage.cpp)
rotorsim_test_plugin(bad_abi plugins/BadAbi.cpp)
rotorsim_test_plugin(duplicate_tag plugins/DuplicateTag.cpp)
add_library(no_entry_point MODULE plugins/NoEntryPoint.cpp)
set_target_properties(no_entry_point PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ROTORSIM_TEST_PLUGIN_DIR})
foreach(check check_two_dof check_blade_damage)
  string(REPLACE "check_" "" dir ${check})
  add_executable(${check} ${PROJECT_SOURCE_DIR}/examples/plugins/${dir}/${check}.cpp)
  target_link_libraries(${check} PRIVATE rotorsim)
endforeach()
add_test(NAME Plugins.TwoDofRollLatMatchesItsClosedForm
         COMMAND check_two_dof ${PROJECT_SOURCE_DIR}/examples/plugins/two_dof/two_dof.xml)
add_test(NAME Plugins.BladeDamageUnbalancesTheRotor
         COMMAND check_blade_damage ${PROJECT_SOURCE_DIR}/examples/plugins/blade_damage/uh60a_stand.xml)
set_tests_properties(Plugins.TwoDofRollLatMatchesItsClosedForm Plugins.BladeDamageUnbalancesTheRotor
                     PROPERTIES ENVIRONMENT "ROTORSIM_PLUGIN_PATH=${ROTORSIM_TEST_PLUGIN_DIR}" TIMEOUT 600)
target_link_libraries(test_registry PRIVATE rotorsim_plugin) # it defines components: the extension API (Simbody)
add_dependencies(test_plugins two_dof_roll_lat blade_damage bad_abi duplicate_tag no_entry_point)
add_dependencies(test_scripts two_dof_roll_lat rotorsim_cli)
add_dependencies(test_freqresp two_dof_roll_lat rotorsim_cli)
target_link_libraries(test_freqresp PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_plugins PRIVATE ROTORSIM_TEST_PLUGIN_DIR="${ROTORSIM_TEST_PLUGIN_DIR}")
add_dependencies(test_trim rotorsim_cli)
add_dependencies(test_sweep rotorsim_cli)
target_link_libraries(test_sweep PRIVATE nlohmann_json::nlohmann_json)
# the adapters (docs/adapters.md): the CLI with the blade-damage plugin, the Python tool, WGS-84 helpers
target_link_libraries(test_adapters PRIVATE rotorsim_adapters)
add_dependencies(test_adapters rotorsim_cli blade_damage)
# the batch tests: the generator's code (rotorsim_batch) and, when the build has MPI, mpirun
add_dependencies(test_batch rotorsim_cli)
target_link_libraries(test_batch PRIVATE rotorsim_batch)
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(test_batch PRIVATE ROTORSIM_TEST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
