# A host simulator linking rotorsim the way a user would: find_package on the
# installed package. Public headers are plain C++ (no Simbody), so the host
# may use any standard from C++17 up.
cmake_minimum_required(VERSION 3.16)
project(rotorsim_host_sim LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(rotorsim 0.1 REQUIRED CONFIG)
add_executable(host_sim main.cpp)
target_link_libraries(host_sim PRIVATE rotorsim::rotorsim)
