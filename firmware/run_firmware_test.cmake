# ctest driver of wolfpack_add_firmware_test() (cmake/WolfpackFirmware.cmake):
#   cmake -DQEMU=… -DQEMU_EXTRA=… -DELF=… -DTIMEOUT=… -DWORK_DIR=… [-DHOST=… -DCOMPARE=… -DRTOL=… -DATOL=…] -P run_firmware_test.cmake
# Runs ELF on QEMU's mps2-an386 (exit status = main's return value, via semihosting), and with HOST
# runs the host build too and compares the two outputs with the COMPARE tool.
cmake_minimum_required(VERSION 3.21)

file(MAKE_DIRECTORY "${WORK_DIR}")
get_filename_component(_name "${ELF}" NAME_WLE)

if(HOST)
  execute_process(COMMAND "${HOST}" OUTPUT_VARIABLE _host_out ERROR_VARIABLE _host_err
    RESULT_VARIABLE _host_rc TIMEOUT ${TIMEOUT})
  file(WRITE "${WORK_DIR}/host.out" "${_host_out}")
  if(NOT _host_rc STREQUAL "0")
    message(FATAL_ERROR "host reference ${HOST} failed (${_host_rc}):\n${_host_out}${_host_err}")
  endif()
endif()

string(TIMESTAMP _t0 "%s%f")
execute_process(
  COMMAND "${QEMU}" -M mps2-an386 -nographic -monitor none -serial none ${QEMU_EXTRA}
          -semihosting-config enable=on,target=native -kernel "${ELF}"
  OUTPUT_VARIABLE _out ERROR_VARIABLE _err RESULT_VARIABLE _rc TIMEOUT ${TIMEOUT})
string(TIMESTAMP _t1 "%s%f")
math(EXPR _ms "(${_t1} - ${_t0}) / 1000")
list(JOIN QEMU_EXTRA " " _extra)
file(WRITE "${WORK_DIR}/qemu.out" "${_out}")
message("--- ${_name} on mps2-an386 (qemu ${_extra}, ${_ms} ms wall) ---\n${_out}${_err}")
if(NOT _rc STREQUAL "0")
  message(FATAL_ERROR "${_name}: the firmware run failed: ${_rc} (3 = fault exception; a timeout is a hang)")
endif()

if(HOST)
  execute_process(COMMAND "${COMPARE}" "${WORK_DIR}/host.out" "${WORK_DIR}/qemu.out" "${RTOL}" "${ATOL}"
    RESULT_VARIABLE _cmp_rc)
  if(NOT _cmp_rc STREQUAL "0")
    message(FATAL_ERROR "${_name}: the firmware output differs from the host's (${HOST}):\n${_host_out}")
  endif()
endif()
