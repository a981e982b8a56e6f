# vbeltcore Python package: the compiled module vbeltcore._core (pybind11)
# behind the pure-Python package python/vbeltcore.
#
# Build tree layout (importable with PYTHONPATH=<build>/python):
#   <build>/python/vbeltcore/__init__.py ...   copies of python/vbeltcore/*
#   <build>/python/vbeltcore/_core.<abi>.so    the compiled module
# Under scikit-build-core (pip install .) the module is installed into the
# wheel's vbeltcore/ package next to the pure-Python files.

find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)

# pybind11 must be pip's 3.x (>= 2.12): Debian's pybind11-dev 2.10 returns
# wrong numpy arrays with NumPy 2. Ask the selected Python where its copy is.
if(NOT pybind11_DIR)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
    OUTPUT_VARIABLE _vbelt_pybind11_dir
    OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _vbelt_pybind11_rc
    ERROR_QUIET)
  if(_vbelt_pybind11_rc EQUAL 0 AND EXISTS "${_vbelt_pybind11_dir}")
    set(pybind11_DIR "${_vbelt_pybind11_dir}" CACHE PATH "pybind11 CMake config directory (pip's pybind11)")
  endif()
endif()
set(_vbelt_pybind11_dir_given "${pybind11_DIR}")
find_package(pybind11 2.12 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR
    "pybind11 >= 2.12 not found (looked in pybind11_DIR='${_vbelt_pybind11_dir_given}'). Install it for "
    "${Python_EXECUTABLE} with `python3 -m pip install pybind11` and configure with "
    "-Dpybind11_DIR=$(python3 -m pybind11 --cmakedir), or set VBELT_BUILD_PYTHON=OFF. "
    "Do not use Debian's pybind11-dev.")
endif()
message(STATUS "vbeltcore: pybind11 ${pybind11_VERSION} from ${pybind11_DIR}; Python ${Python_VERSION} at ${Python_EXECUTABLE}")

# pybind11 enables LTO in Release unless this is set; LTO makes every rebuild slow.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)

file(GLOB VBELT_BIND_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
pybind11_add_module(_core MODULE ${VBELT_BIND_SOURCES})
target_link_libraries(_core PRIVATE vbelt::vbelt)
target_include_directories(_core PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_compile_definitions(_core PRIVATE VBELTCORE_VERSION="${PROJECT_VERSION}")
set_target_properties(_core PROPERTIES INTERPROCEDURAL_OPTIMIZATION OFF)
vbelt_project_warnings(_core)

set(VBELT_PYTHON_BUILD_DIR "${CMAKE_CURRENT_BINARY_DIR}")  # goes on PYTHONPATH
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${VBELT_PYTHON_BUILD_DIR}/vbeltcore")

# Copy the pure-Python package next to the compiled module on every build.
file(GLOB VBELT_PY_FILES CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/vbeltcore"
     "${CMAKE_CURRENT_SOURCE_DIR}/vbeltcore/*.py" "${CMAKE_CURRENT_SOURCE_DIR}/vbeltcore/*.pyi"
     "${CMAKE_CURRENT_SOURCE_DIR}/vbeltcore/py.typed")
set(_vbelt_py_outputs "")
foreach(f ${VBELT_PY_FILES})
  add_custom_command(
    OUTPUT "${VBELT_PYTHON_BUILD_DIR}/vbeltcore/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/vbeltcore/${f}"
            "${VBELT_PYTHON_BUILD_DIR}/vbeltcore/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vbeltcore/${f}"
    COMMENT "vbeltcore: copying ${f}")
  list(APPEND _vbelt_py_outputs "${VBELT_PYTHON_BUILD_DIR}/vbeltcore/${f}")
endforeach()
add_custom_target(vbeltcore_python_files ALL DEPENDS ${_vbelt_py_outputs})
add_dependencies(_core vbeltcore_python_files)

if(SKBUILD)
  install(TARGETS _core LIBRARY DESTINATION vbeltcore)
endif()

# pytest suite (tests/python), run by ctest with the build-tree package.
if(VBELT_BUILD_TESTS)
  add_test(NAME python/pytest
           COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${PROJECT_SOURCE_DIR}/tests/python")
  set(_vbelt_test_env
      "PYTHONPATH=${VBELT_PYTHON_BUILD_DIR}"
      "MPLBACKEND=Agg"
      "VBELT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(TARGET belt_sim)
    list(APPEND _vbelt_test_env "VBELT_BELT_SIM=$<TARGET_FILE:belt_sim>")
  endif()
  set_tests_properties(python/pytest PROPERTIES
    ENVIRONMENT "${_vbelt_test_env}"
    LABELS python
    TIMEOUT 900)
  # The committed stub python/vbeltcore/_core.pyi against one generated from
  # the built module (needs pybind11-stubgen, installed by scripts/setup.sh).
  add_test(NAME python/stub_matches_module
           COMMAND "${Python_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/tools/generate_stubs.py" --check)
  set_tests_properties(python/stub_matches_module PROPERTIES
    ENVIRONMENT "PYTHONPATH=${VBELT_PYTHON_BUILD_DIR}"
    LABELS python
    TIMEOUT 120)
endif()
