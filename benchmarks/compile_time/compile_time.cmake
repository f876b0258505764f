# compile_time_bench: the CPU time and peak memory of compiling representative user TUs at -O2, one
# at a time, with Ceres' hello world as the yardstick in the same run (benchmarks/README: targets).
#   cmake -DBUILD_DIR=<build> "-DSOURCES=<file>;…" -DOUT=<table> -P compile_time.cmake
# Each TU is compiled with the exact command of its target (compile_commands.json), -O3 → -O2, the
# object to a scratch file; /usr/bin/time gives user+system seconds and the maximum resident set.
cmake_minimum_required(VERSION 3.21)
file(READ "${BUILD_DIR}/compile_commands.json" _db)
string(JSON _n LENGTH "${_db}")
math(EXPR _last "${_n} - 1")
set(_scratch "${BUILD_DIR}/compile_time_bench")
file(MAKE_DIRECTORY "${_scratch}")
set(_table "| translation unit | CPU s | peak MB |\n|---|---|---|\n")
foreach(_src IN LISTS SOURCES)
  set(_cmd "")
  foreach(_i RANGE ${_last})
    string(JSON _file GET "${_db}" ${_i} file)
    if(_file STREQUAL _src)
      string(JSON _cmd GET "${_db}" ${_i} command)
      string(JSON _dir GET "${_db}" ${_i} directory)
      break()
    endif()
  endforeach()
  if(_cmd STREQUAL "")
    message(FATAL_ERROR "compile_time_bench: ${_src} is not in ${BUILD_DIR}/compile_commands.json")
  endif()
  string(REGEX REPLACE " -O[0-3s] " " " _cmd " ${_cmd} ")
  string(REGEX REPLACE " -o [^ ]+ " " -O2 -o ${_scratch}/tu.o " _cmd "${_cmd}")
  string(REGEX REPLACE "^ *[^ ]*tu_time\\.sh [^ ]+ " "" _cmd "${_cmd}")  # not through the build's launcher
  execute_process(COMMAND sh -c "/usr/bin/time -f '%U %S %M' -o '${_scratch}/time.txt' ${_cmd}"
                  WORKING_DIRECTORY "${_dir}" RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "compile_time_bench: compiling ${_src} failed")
  endif()
  execute_process(COMMAND awk "{ printf \"%.1f | %.0f\", $1 + $2, $3 / 1024 }" "${_scratch}/time.txt"
                  OUTPUT_VARIABLE _row)
  file(RELATIVE_PATH _rel "${CMAKE_CURRENT_LIST_DIR}/../.." "${_src}")
  message(STATUS "${_rel}: ${_row}")
  string(APPEND _table "| ${_rel} | ${_row} |\n")
endforeach()
message("\n${_table}")
if(OUT)
  file(WRITE "${OUT}" "${_table}")
endif()
