# WolfpackFirmware.cmake — cross-building and running code on a Cortex-M4F (QEMU mps2-an386).
#
# The host project is built by the host g++; firmware is built by invoking arm-none-eabi-g++ directly
# through custom commands (with depfiles, so a header change rebuilds exactly what uses it). No
# second CMake project, no toolchain file: one configure, and the ELF files build with `all`.
#
#   wolfpack_embedded_headers(<out-var>)
#       The public headers that must be embedded-safe (docs/conventions.md): meta/, lie/, state/,
#       motion/, solver/tiny/, except the printing headers *_io.hpp. Absolute paths, sorted.
#
#   wolfpack_add_firmware_program(<name> SOURCES <src...> [DEFINITIONS <d...>] [INCLUDE_DIRECTORIES <dir...>])
#       Cross-builds <name>.elf in the current binary dir, linked with the harness in firmware/
#       (startup.c, mps2_an386.ld, newlib semihosting). Sources may be .c or .cpp (built with
#       -fstack-usage: <name>.fw/<source>.su); WOLFPACK_FIRMWARE=1 is defined, wolfpack's include/
#       and Eigen are on the include path, firmware/wolfpack_fw.h too.
#       Creates the custom target <name> (part of `all`). Sets <name>_ELF in the caller's scope.
#
#   wolfpack_add_firmware_test(<name> SOURCES <src...> [EXPECTED_OUTPUT_FROM <host-target>]
#                              [DEFINITIONS <d...>] [INCLUDE_DIRECTORIES <dir...>]
#                              [RTOL <r>] [ATOL <a>] [ICOUNT] [TIMEOUT <seconds>] [LABELS <l...>])
#       wolfpack_add_firmware_program(), then a ctest <name> that runs it under QEMU and passes when
#       the program returns 0 from main() and, with EXPECTED_OUTPUT_FROM, when its output matches the
#       host executable's output: same lines, same words, every number within ATOL + RTOL·|host|
#       (defaults RTOL 1e-4, ATOL 1e-5). Lines starting with '#' are notes (instruction counts, …)
#       and are printed but not compared. ICOUNT runs QEMU with `-icount shift=0` and defines
#       WOLFPACK_FW_ICOUNT=1 so the program may report instructions (firmware/wolfpack_fw.h).
#       TIMEOUT (default 60 s) bounds each run. Label: firmware. Sets <name>_ELF like the above; the run's
#       output is kept in <name>.fw/qemu.out.
#
# When WOLFPACK_FIRMWARE_CHECKS is OFF or the tools are missing, the two functions do nothing, so
# callers need no guard. WOLFPACK_FIRMWARE_ENABLED tells which case holds.

set(WOLFPACK_FIRMWARE_DIR "${PROJECT_SOURCE_DIR}/firmware")

function(wolfpack_embedded_headers out_var)
  set(_root "${PROJECT_SOURCE_DIR}/include/wolfpack")
  file(GLOB_RECURSE _headers CONFIGURE_DEPENDS
    "${_root}/meta/*.hpp" "${_root}/lie/*.hpp" "${_root}/state/*.hpp"
    "${_root}/motion/*.hpp" "${_root}/solver/tiny/*.hpp")
  list(FILTER _headers EXCLUDE REGEX "_io\\.hpp$")
  list(SORT _headers)
  set(${out_var} "${_headers}" PARENT_SCOPE)
endfunction()

set(WOLFPACK_FIRMWARE_ENABLED OFF)
if(WOLFPACK_FIRMWARE_CHECKS)
  find_program(WOLFPACK_ARM_CXX arm-none-eabi-g++)
  find_program(WOLFPACK_ARM_CC arm-none-eabi-gcc)
  find_program(WOLFPACK_ARM_SIZE arm-none-eabi-size)
  find_program(WOLFPACK_ARM_NM arm-none-eabi-nm)
  find_program(WOLFPACK_QEMU_ARM qemu-system-arm)
  if(WOLFPACK_ARM_CXX AND WOLFPACK_ARM_CC AND WOLFPACK_ARM_SIZE AND WOLFPACK_ARM_NM AND WOLFPACK_QEMU_ARM)
    set(WOLFPACK_FIRMWARE_ENABLED ON)
  else()
    message(WARNING "WOLFPACK_FIRMWARE_CHECKS is ON but arm-none-eabi-{g++,gcc,size,nm} or qemu-system-arm "
      "is missing: the firmware checks are not built (Debian: gcc-arm-none-eabi libnewlib-arm-none-eabi "
      "libstdc++-arm-none-eabi-newlib qemu-system-arm).")
  endif()
endif()

# The target, exactly as docs/conventions.md states it (+ section GC so sizes count what is used).
set(WOLFPACK_FIRMWARE_ARCH_FLAGS -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
# Optimization: -O2 with Eigen's EIGEN_STRONG_INLINE made always_inline. GCC's inliner, alone, leaves
# Eigen's per-coefficient kernels (assignCoeff, evalTo, ...) as calls at -Os and at -O2: one IMU sample
# with covariance costs 12,976 instructions at -Os and 3,152 at -O2 that way, 3,035 and 1,913 with the
# forced inlining (docs/firmware.md has the table). Eigen leaves the macro to the user (#ifndef).
set(WOLFPACK_FIRMWARE_OPT_FLAGS -O2 "-DEIGEN_STRONG_INLINE=__attribute__((always_inline)) inline"
  CACHE STRING "Optimization flags of the firmware builds (a ;-list)")
# -Wno-psabi: silences GCC's note that the AAPCS passing of some Eigen types changed in GCC 7.1.
set(WOLFPACK_FIRMWARE_CXX_FLAGS -std=c++20 -fno-exceptions -fno-rtti -DEIGEN_NO_MALLOC ${WOLFPACK_FIRMWARE_OPT_FLAGS}
  -ffunction-sections -fdata-sections -Wall -Wextra -Wpedantic -Werror -Wno-psabi)
set(WOLFPACK_FIRMWARE_C_FLAGS -std=c11 -Os -ffunction-sections -fdata-sections -Wall -Wextra -Wpedantic -Werror)

# Include flags: wolfpack's headers are ours (warnings count); Eigen's are a system library's.
if(WOLFPACK_FIRMWARE_ENABLED)
  get_target_property(_wolfpack_eigen_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  set(WOLFPACK_FIRMWARE_INCLUDE_FLAGS "-I${PROJECT_SOURCE_DIR}/include" "-I${WOLFPACK_FIRMWARE_DIR}")
  foreach(_dir IN LISTS _wolfpack_eigen_dirs)
    list(APPEND WOLFPACK_FIRMWARE_INCLUDE_FLAGS "-isystem" "${_dir}")
  endforeach()
endif()

# _wolfpack_firmware_compile(<obj> <src> [flags...]): one cross-compiled object, rebuilt via its depfile.
function(_wolfpack_firmware_compile obj src)
  get_filename_component(_ext "${src}" LAST_EXT)
  if(_ext STREQUAL ".c")
    set(_cc "${WOLFPACK_ARM_CC}")
    set(_lang_flags ${WOLFPACK_FIRMWARE_C_FLAGS})
  else()
    set(_cc "${WOLFPACK_ARM_CXX}")
    set(_lang_flags ${WOLFPACK_FIRMWARE_CXX_FLAGS})
  endif()
  file(RELATIVE_PATH _rel "${CMAKE_BINARY_DIR}" "${obj}")
  get_filename_component(_obj_dir "${obj}" DIRECTORY)
  file(MAKE_DIRECTORY "${_obj_dir}")
  add_custom_command(OUTPUT "${obj}"
    COMMAND "${_cc}" ${WOLFPACK_FIRMWARE_ARCH_FLAGS} ${_lang_flags} ${WOLFPACK_FIRMWARE_INCLUDE_FLAGS}
            ${ARGN} -MD -MF "${obj}.d" -c "${src}" -o "${obj}"
    DEPENDS "${src}"
    DEPFILE "${obj}.d"
    COMMENT "Cross-compiling (Cortex-M4F) ${_rel}"
    COMMAND_EXPAND_LISTS VERBATIM)
endfunction()

function(wolfpack_add_firmware_program name)
  if(NOT WOLFPACK_FIRMWARE_ENABLED)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEFINITIONS;INCLUDE_DIRECTORIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "wolfpack_add_firmware_program(${name}): SOURCES is required")
  endif()
  set(_dir "${CMAKE_CURRENT_BINARY_DIR}/${name}.fw")
  # -fstack-usage: <obj without .o>.su next to each object, for firmware/program_report.cmake.
  set(_flags -DWOLFPACK_FIRMWARE=1 -fstack-usage)
  foreach(_d IN LISTS ARG_DEFINITIONS)
    list(APPEND _flags "-D${_d}")
  endforeach()
  foreach(_i IN LISTS ARG_INCLUDE_DIRECTORIES)
    get_filename_component(_i "${_i}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND _flags "-I${_i}")
  endforeach()
  set(_objs)
  foreach(_src IN LISTS ARG_SOURCES ITEMS "${WOLFPACK_FIRMWARE_DIR}/startup.c")
    get_filename_component(_src "${_src}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    get_filename_component(_base "${_src}" NAME)
    set(_obj "${_dir}/${_base}.o")
    _wolfpack_firmware_compile("${_obj}" "${_src}" ${_flags})
    list(APPEND _objs "${_obj}")
  endforeach()
  set(_elf "${CMAKE_CURRENT_BINARY_DIR}/${name}.elf")
  set(_ld "${WOLFPACK_FIRMWARE_DIR}/mps2_an386.ld")
  add_custom_command(OUTPUT "${_elf}"
    COMMAND "${WOLFPACK_ARM_CXX}" ${WOLFPACK_FIRMWARE_ARCH_FLAGS} --specs=rdimon.specs -nostartfiles
            -T "${_ld}" -Wl,--gc-sections "-Wl,-Map=${_dir}/${name}.map" ${_objs} -lrdimon -o "${_elf}"
    COMMAND "${WOLFPACK_ARM_SIZE}" "${_elf}"
    DEPENDS ${_objs} "${_ld}"
    COMMENT "Linking firmware ${name}.elf"
    VERBATIM)
  add_custom_target(${name} ALL DEPENDS "${_elf}")
  set(${name}_ELF "${_elf}" PARENT_SCOPE)
endfunction()

function(wolfpack_add_firmware_test name)
  if(NOT WOLFPACK_FIRMWARE_ENABLED)
    return()
  endif()
  cmake_parse_arguments(ARG "ICOUNT" "EXPECTED_OUTPUT_FROM;RTOL;ATOL;TIMEOUT"
    "SOURCES;DEFINITIONS;INCLUDE_DIRECTORIES;LABELS" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "wolfpack_add_firmware_test(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT DEFINED ARG_RTOL)
    set(ARG_RTOL 1e-4)
  endif()
  if(NOT DEFINED ARG_ATOL)
    set(ARG_ATOL 1e-5)
  endif()
  if(NOT DEFINED ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  set(_defs ${ARG_DEFINITIONS})
  set(_qemu_extra)
  if(ARG_ICOUNT)
    list(APPEND _defs WOLFPACK_FW_ICOUNT=1)
    set(_qemu_extra -icount shift=0)
  endif()
  wolfpack_add_firmware_program(${name} SOURCES ${ARG_SOURCES} DEFINITIONS ${_defs}
    INCLUDE_DIRECTORIES ${ARG_INCLUDE_DIRECTORIES})
  set(_host_args)
  if(ARG_EXPECTED_OUTPUT_FROM)
    set(_host_args "-DHOST=$<TARGET_FILE:${ARG_EXPECTED_OUTPUT_FROM}>"
      "-DCOMPARE=$<TARGET_FILE:wolfpack_fw_compare>" -DRTOL=${ARG_RTOL} -DATOL=${ARG_ATOL})
  endif()
  add_test(NAME ${name} COMMAND "${CMAKE_COMMAND}"
    "-DQEMU=${WOLFPACK_QEMU_ARM}" "-DQEMU_EXTRA=${_qemu_extra}" "-DELF=${${name}_ELF}"
    "-DTIMEOUT=${ARG_TIMEOUT}" "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name}.fw" ${_host_args}
    -P "${WOLFPACK_FIRMWARE_DIR}/run_firmware_test.cmake")
  math(EXPR _ctest_timeout "2 * ${ARG_TIMEOUT} + 10")
  set_tests_properties(${name} PROPERTIES LABELS "firmware;${ARG_LABELS}" TIMEOUT ${_ctest_timeout})
  set(${name}_ELF "${${name}_ELF}" PARENT_SCOPE)
endfunction()
