# ctest driver of the embedded check (firmware/CMakeLists.txt):
#   cmake -DCXX=<arm-none-eabi-g++> -DSIZE=… -DNM=… -DOBJ=… -DSU=… -DSCALAR=… -DMAX_FRAME=<bytes>
#         -DFLAGS=<arch flags> -P size_report.cmake
# Reports the code size of the cross-compiled embedded_check object, per Lie group the flash cost of
# its whole API (the group's entry point linked alone with --gc-sections, libm and libgcc included:
# soft double arithmetic counts), and the largest stack frames. Fails when the object references
# allocation or exception machinery, has an unbounded dynamic stack frame, or a library function's
# frame exceeds MAX_FRAME.
cmake_minimum_required(VERSION 3.21)
set(_failures "")

execute_process(COMMAND "${SIZE}" "${OBJ}" OUTPUT_VARIABLE _size RESULT_VARIABLE _rc)
if(NOT _rc STREQUAL "0")
  message(FATAL_ERROR "${SIZE} ${OBJ} failed")
endif()
message("--- embedded check, Scalar = ${SCALAR} (-Os -DNDEBUG): the object ---\n${_size}")

# Per entry point (a Lie group's whole API with Jacobians; TimeStamp arithmetic): link it alone,
# keep only what it reaches.
execute_process(COMMAND "${NM}" --defined-only "${OBJ}" OUTPUT_VARIABLE _nm)
string(REGEX MATCHALL "T wolfpack_fw_[a-z0-9_]+" _entries "${_nm}")
get_filename_component(_dir "${OBJ}" DIRECTORY)
foreach(_entry IN LISTS _entries)
  string(REPLACE "T " "" _entry "${_entry}")
  string(REPLACE "wolfpack_fw_" "" _group "${_entry}")
  set(_elf "${_dir}/${_entry}_${SCALAR}.elf")
  execute_process(COMMAND "${CXX}" ${FLAGS} -nostartfiles --specs=nosys.specs -Wl,--gc-sections
      "-Wl,-e,${_entry}" "${OBJ}" -lm -o "${_elf}" RESULT_VARIABLE _rc ERROR_VARIABLE _err)
  if(NOT _rc STREQUAL "0")
    list(APPEND _failures "linking ${_entry} alone failed: ${_err}")
    continue()
  endif()
  execute_process(COMMAND "${SIZE}" "${_elf}" OUTPUT_VARIABLE _esize)
  string(REGEX MATCH "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" _m "${_esize}")
  message("  ${_group}<${SCALAR}> linked alone: ${CMAKE_MATCH_1} bytes of flash (text), "
    "${CMAKE_MATCH_2} data, ${CMAKE_MATCH_3} bss")
endforeach()
if(NOT _entries)
  message("  (no Lie group header exists yet: only the compilation of the embedded headers was checked)")
endif()

# Nothing embedded may allocate or throw (EIGEN_NO_MALLOC is an assert, off under NDEBUG: check the links).
execute_process(COMMAND "${NM}" -u "${OBJ}" OUTPUT_VARIABLE _undef)
string(REGEX REPLACE "[ \t]*U " "" _undef "${_undef}")
string(STRIP "${_undef}" _undef)
string(REPLACE "\n" ";" _undef "${_undef}")
set(_forbidden "")
foreach(_sym IN LISTS _undef)
  if(_sym MATCHES "^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|_Zn[wa]|_Zd[la]|__cxa_allocate_exception|__cxa_throw|__cxa_begin_catch|__gxx_personality|_ZTI)")
    list(APPEND _forbidden "${_sym}")
  endif()
endforeach()
if(_forbidden)
  list(APPEND _failures "references allocation or exception machinery: ${_forbidden}")
endif()
list(JOIN _undef " " _undef_text)
message("  run-time library references: ${_undef_text}")

# Stack frames: <file>:<line>:<col>:<function>\t<bytes>\t<static|dynamic|dynamic,bounded>. The harness's
# own functions (exerciseGroup, exerciseMotion, the entry points) hold every Jacobian at once: reported,
# not budgeted. The motion layer's largest frame is reported on its own line.
# Template argument lists hold ';' (CMake's list separator) and "[with …]" (brackets suspend it): read
# the file whole and neutralize both before splitting it into lines.
file(READ "${SU}" _su)
string(REPLACE ";" "," _su "${_su}")
string(REPLACE "[" "{" _su "${_su}")
string(REPLACE "]" "}" _su "${_su}")
string(REPLACE "\n" ";" _su "${_su}")
set(_lib_max 0)
set(_lib_fn "none")
set(_harness_max 0)
set(_harness_fn "none")
set(_motion_max 0)
set(_motion_fn "none")
set(_n 0)
foreach(_line IN LISTS _su)
  if(NOT _line MATCHES "^.*:[0-9]+:[0-9]+:([^\t]*)\t([0-9]+)\t(.*)$")
    continue()
  endif()
  set(_fn "${CMAKE_MATCH_1}")
  set(_bytes "${CMAKE_MATCH_2}")
  math(EXPR _n "${_n} + 1")
  if(CMAKE_MATCH_3 STREQUAL "dynamic")
    list(APPEND _failures "unbounded dynamic stack frame (alloca/VLA) in ${_fn}")
  endif()
  if(_fn MATCHES "wolfpack::motion::" AND NOT _fn MATCHES "exerciseMotion" AND _bytes GREATER _motion_max)
    set(_motion_max ${_bytes})
    set(_motion_fn "${_fn}")
  endif()
  if(_fn MATCHES "exerciseGroup|exerciseMotion|wolfpack_fw_")
    if(_bytes GREATER _harness_max)
      set(_harness_max ${_bytes})
      set(_harness_fn "${_fn}")
    endif()
  elseif(_bytes GREATER _lib_max)
    set(_lib_max ${_bytes})
    set(_lib_fn "${_fn}")
  endif()
endforeach()
if(_n EQUAL 0 AND _entries)
  list(APPEND _failures "no function in ${SU}: was the object built with -fstack-usage?")
endif()
message("  -fstack-usage, ${_n} functions: largest library frame ${_lib_max} bytes (${_lib_fn}), budget ${MAX_FRAME};"
  " largest harness frame ${_harness_max} bytes (${_harness_fn}; it holds every Jacobian of the group at once)")
message("  largest motion-layer frame (not inlined into the harness): ${_motion_max} bytes (${_motion_fn})")
if(_lib_max GREATER MAX_FRAME)
  list(APPEND _failures "a library stack frame of ${_lib_max} bytes (${_lib_fn}) exceeds ${MAX_FRAME}")
endif()

if(_failures)
  string(REPLACE ";" "\n  " _failures "${_failures}")
  message(FATAL_ERROR "embedded check (${SCALAR}) failed:\n  ${_failures}")
endif()
