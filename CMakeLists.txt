cmake_minimum_required(VERSION 3.18)
project(vbeltcore VERSION 0.1.0 DESCRIPTION "V-belt temperature and life prediction" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the library also links into the Python module
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

option(VBELT_BUILD_TESTS "Build the GoogleTest and pytest suites" ON)
option(VBELT_BUILD_PYTHON "Build the pybind11 module vbeltcore._core" ON)
option(VBELT_BUILD_BENCH "Build the benchmark programs in bench/" ON)
option(VBELT_BUILD_APPS "Build belt_sim" ON)
option(VBELT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

if(VBELT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for project code only (not for third-party headers).
function(vbelt_project_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode arkode kinsol nvecserial sunmatrixsparse sunlinsolklu)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# ---- the library: one target, one folder per stage --------------------------
file(GLOB_RECURSE VBELT_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/*.cpp")
add_library(vbelt ${VBELT_SOURCES})
add_library(vbelt::vbelt ALIAS vbelt)
target_include_directories(vbelt
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vbelt
  PUBLIC Eigen3::Eigen
  PRIVATE CHOLMOD::CHOLMOD SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::kinsol SUNDIALS::nvecserial
          SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu yaml-cpp nlohmann_json::nlohmann_json
          Threads::Threads)
target_compile_definitions(vbelt PUBLIC VBELT_VERSION="${PROJECT_VERSION}")
vbelt_project_warnings(vbelt)

if(VBELT_BUILD_APPS)
  find_package(CLI11 2.1 REQUIRED)
  add_subdirectory(apps)
endif()
if(VBELT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(VBELT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(VbeltTesting)
  add_subdirectory(tests)
endif()
if(VBELT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
