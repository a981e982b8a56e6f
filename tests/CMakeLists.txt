# tests/<label>/<area>/test_*.cpp → one GoogleTest executable per folder.
foreach(label unit verification regression)
  file(GLOB areas LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/${label}/*")
  foreach(dir ${areas})
    if(IS_DIRECTORY "${dir}")
      vbelt_add_gtest_dir(${label} "${dir}")
    endif()
  endforeach()
endforeach()
