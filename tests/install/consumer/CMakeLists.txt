# A C++ project that uses an installed vbeltcore the way a user would:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.18)
project(vbelt_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(vbelt 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE vbelt::vbelt)
