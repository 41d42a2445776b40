# Host programs built against the INSTALLED package, as a user's simulator is (scripts/run-tests.sh
# stages an install and runs tests/host/run.sh): the C++ host API, the C API from C, and an FMI 2.0
# importer of build/rotorsim.fmu that loads it with dlopen.
cmake_minimum_required(VERSION 3.16)
project(rotorsim_host_tests LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_C_STANDARD 99)
find_package(rotorsim 0.1 REQUIRED CONFIG)
find_package(Threads REQUIRED)
add_executable(host_api host_api.cpp)
target_link_libraries(host_api PRIVATE rotorsim::rotorsim Threads::Threads)
target_compile_options(host_api PRIVATE -Wall -Wextra -Werror)
add_executable(capi_c capi.c)
target_link_libraries(capi_c PRIVATE rotorsim::rotorsim m)
target_compile_options(capi_c PRIVATE -Wall -Wextra -Werror)
# the importer links neither rotorsim nor its headers: the FMU brings its own library
add_executable(fmu_driver fmu_driver.cpp)
target_include_directories(fmu_driver PRIVATE ${FMI2_INCLUDE_DIR})
target_link_libraries(fmu_driver PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(fmu_driver PRIVATE -Wall -Wextra -Werror)

# the README's library snippet, as written, in a main(): run from the source tree on the default model
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/../../README.md readme)
string(FIND "${readme}" "## As a library" at)
string(SUBSTRING "${readme}" ${at} -1 readme)
string(FIND "${readme}" "```cpp\n" begin)
string(FIND "${readme}" "\n```\n" end)
math(EXPR begin "${begin} + 7")
math(EXPR length "${end} - ${begin}")
string(SUBSTRING "${readme}" ${begin} ${length} snippet)
string(REPLACE "#include <rotorsim/Simulation.h>\n" "" body "${snippet}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme_snippet.cpp
  "// extracted from README.md by tests/host/CMakeLists.txt: do not edit\n#include <rotorsim/Simulation.h>\n#include <cstdio>\nint main() {\n${body}\n    (void)beta;\n    (void)s;\n    return 0;\n}\n")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../../README.md)
add_executable(readme_snippet ${CMAKE_CURRENT_BINARY_DIR}/readme_snippet.cpp)
target_link_libraries(readme_snippet PRIVATE rotorsim::rotorsim)
target_compile_options(readme_snippet PRIVATE -Wall -Wextra -Werror)
