# The layering of docs/design.md, checked on the build tree (cmake -P, from ctest):
# - each probe target of tests/CMakeLists.txt links one library and includes one header;
#   the allowed ones must build and the forbidden ones must fail for want of the header;
# - no source reaches another folder by a relative include ("../"), which would bypass
#   the include roots.
# Arguments: -DBUILD_DIR=... -DSOURCE_DIR=... -DPROBES="name:expect,..." (expect: ok | fail)
string(REPLACE "," ";" PROBES "${PROBES}")
foreach(p IN LISTS PROBES)
  string(REPLACE ":" ";" parts "${p}")
  list(GET parts 0 name)
  list(GET parts 1 expect)
  execute_process(COMMAND ${CMAKE_COMMAND} --build "${BUILD_DIR}" --target ${name}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(expect STREQUAL "ok" AND NOT rc EQUAL 0)
    message(FATAL_ERROR "layering probe ${name} should build and does not:\n${out}${err}")
  endif()
  if(expect STREQUAL "fail")
    if(rc EQUAL 0)
      message(FATAL_ERROR "layering probe ${name} builds, but its target does not link the "
                          "library whose header it includes")
    endif()
    if(NOT "${out}${err}" MATCHES "file not found|No such file")
      message(FATAL_ERROR "layering probe ${name} fails for another reason than the missing "
                          "header:\n${out}${err}")
    endif()
  endif()
  message(STATUS "${name}: ${expect}")
endforeach()

file(GLOB_RECURSE sources RELATIVE "${SOURCE_DIR}"
     "${SOURCE_DIR}/base/*" "${SOURCE_DIR}/micro/*" "${SOURCE_DIR}/macro/*"
     "${SOURCE_DIR}/coupling/*" "${SOURCE_DIR}/lab/*" "${SOURCE_DIR}/diagnose/*"
     "${SOURCE_DIR}/apps/*" "${SOURCE_DIR}/tests/*")
foreach(f IN LISTS sources)
  if(f MATCHES "\\.(h|cpp)$")
    file(STRINGS "${SOURCE_DIR}/${f}" bad REGEX "^[ \t]*#[ \t]*include[ \t]*\"\\.\\./")
    if(bad)
      message(FATAL_ERROR "${f}: relative include across folders: ${bad}")
    endif()
  endif()
endforeach()
list(LENGTH PROBES n)
list(LENGTH sources m)
message(STATUS "layering: ${n} probes as expected, ${m} files without relative includes")
