# ctest driver: install the build tree into a fresh prefix, then configure,
# build and run tests/install/consumer against that prefix only.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P install_consumer.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f include/vbelt/vbelt.hpp lib/cmake/vbelt/vbeltConfig.cmake lib/cmake/vbelt/vbeltTargets.cmake bin/belt_sim)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "install tree lacks ${f}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/install/consumer" -B "${WORK_DIR}/build" -G Ninja
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_PACKAGE_PREFER_CONFIG=ON)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer" "${SOURCE_DIR}/data/drive_4lz6a.yaml")

# The umbrella header names every public header.
file(READ "${SOURCE_DIR}/include/vbelt/vbelt.hpp" umbrella)
file(GLOB_RECURSE headers RELATIVE "${SOURCE_DIR}/include" "${SOURCE_DIR}/include/vbelt/*/*.hpp")
foreach(h ${headers})
  string(FIND "${umbrella}" "#include \"${h}\"" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "include/vbelt/vbelt.hpp does not include ${h}")
  endif()
endforeach()
