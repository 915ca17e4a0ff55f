# stiffis_add_vcan_test(NAME COMMAND cmd args... [TIMEOUT seconds] [MEMCHECK] [TIMING])
#
# Registers a CTest test (label `vcan`) that runs `cmd args...` through hostsim/vcan/vcan-sandbox,
# i.e. on a real vcan interface: natively when the host kernel has vcan and we are root, else in
# a guest kernel of its own (QEMU with Debian's kernel, or user-mode Linux where only that
# works). The command reads the interface name from $STIFFIS_CAN_IFACE. One CTest test is one
# sandbox run (one guest boot, ~10-25 s under QEMU's TCG), so register a whole GoogleTest
# binary, not each TEST. Generator expressions ($<TARGET_FILE:...>) work in COMMAND.
#
# Sanitizer builds: natively and in QEMU (a real kernel with a full 47-bit user address space)
# the vcan tests run in the ASan/UBSan build as in the release build. AddressSanitizer cannot
# run inside user-mode Linux (its fixed shadow range [0x7fff8000, 0x10007fff8000) lies beyond
# UML's user address space, which ends at 0x7fc0000000: "Shadow memory range interleaves with an
# existing memory mapping"), so where the sandbox picks UML they are not registered in the
# sanitizer build; there, MEMCHECK adds a second test NAME_memcheck in the release build that
# runs the command under valgrind memcheck (which does work inside UML), so the CAN paths still
# get invalid-access checking. The configure step fails if that needs valgrind and it is missing.
#
# TIMING marks a test whose assertions hold the firmware to real-time bounds (500 Hz input,
# 2 ms supervision, stale timeouts), and labels it `timing`. Its sanitizer run needs a CPU that is not emulated: under
# QEMU's TCG the Debug ASan firmware missed up to 141 supervision periods of 2 ms in a row and
# never reported a sample ok within the 200 ms stale timeout (measured), which says nothing
# about memory errors. So a TIMING test runs in the sanitizer build natively and under KVM,
# and in the release build everywhere; under TCG the sanitizer build runs the same bus paths
# at 50 Hz with relaxed bounds instead, checked for correctness only (tests/e2e/e2e_sanitized.sh).

set(STIFFIS_VCAN_SANDBOX ${CMAKE_CURRENT_LIST_DIR}/vcan-sandbox)

# Asked at every configure (the probes' verdicts are cached, so this is quick after the first):
# a build tree configured before a mode started or stopped working follows the host.
execute_process(COMMAND ${STIFFIS_VCAN_SANDBOX} --which
                OUTPUT_VARIABLE _stiffis_vcan_mode OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE _stiffis_vcan_rc)
if(NOT _stiffis_vcan_rc EQUAL 0)
  set(_stiffis_vcan_mode "unavailable")
endif()
set(STIFFIS_VCAN_MODE_DETECTED ${_stiffis_vcan_mode} CACHE INTERNAL "vcan sandbox mode at configure")
message(STATUS "vcan sandbox: ${STIFFIS_VCAN_MODE_DETECTED}")

function(stiffis_add_vcan_test name)
  cmake_parse_arguments(V "MEMCHECK;TIMING" "TIMEOUT" "COMMAND" ${ARGN})
  if(NOT V_COMMAND)
    message(FATAL_ERROR "stiffis_add_vcan_test(${name}): COMMAND is required")
  endif()
  if(NOT V_TIMEOUT)
    set(V_TIMEOUT 300)
  endif()
  if(STIFFIS_VCAN_MODE_DETECTED STREQUAL "unavailable")
    message(FATAL_ERROR "vcan test ${name}: no vcan bus on this host "
                        "(hostsim/vcan/vcan-sandbox --which says why)")
  endif()
  set(under_uml FALSE)
  if(STIFFIS_VCAN_MODE_DETECTED STREQUAL "uml")
    set(under_uml TRUE)
  endif()
  if(STIFFIS_SANITIZE AND under_uml)
    message(STATUS "vcan test ${name}: not registered in this sanitizer build (ASan cannot run "
                   "inside user-mode Linux; the release build runs it, and under memcheck)")
    return()
  endif()
  if(STIFFIS_SANITIZE AND V_TIMING AND STIFFIS_VCAN_MODE_DETECTED STREQUAL "qemu-tcg")
    message(STATUS "vcan test ${name}: timing-bound, so not registered in this sanitizer build "
                   "under QEMU's emulated CPU (the release build runs it)")
    return()
  endif()
  add_test(NAME ${name}
           COMMAND ${STIFFIS_VCAN_SANDBOX} --timeout ${V_TIMEOUT} -- ${V_COMMAND})
  math(EXPR ctest_timeout "${V_TIMEOUT} + 30")
  # One guest at a time: two guests (or a guest and other tests) on a 2-core machine starve
  # each other's timers, and these tests check timing bounds. Label `timing`: tests/run runs
  # those with nothing in the background (`ctest -L timing`), the others beside a build.
  set(labels vcan)
  if(V_TIMING)
    list(APPEND labels timing)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${ctest_timeout} RUN_SERIAL TRUE)
  if(V_MEMCHECK AND under_uml AND NOT STIFFIS_SANITIZE)
    find_program(STIFFIS_VALGRIND valgrind REQUIRED)
    math(EXPR memcheck_timeout "${V_TIMEOUT} * 3")
    math(EXPR memcheck_ctest_timeout "${memcheck_timeout} + 30")
    add_test(NAME ${name}_memcheck
             COMMAND ${STIFFIS_VCAN_SANDBOX} --timeout ${memcheck_timeout} --
                     ${STIFFIS_VALGRIND} -q --error-exitcode=99 --leak-check=no ${V_COMMAND})
    set_tests_properties(${name}_memcheck PROPERTIES LABELS "vcan;memcheck"
                         TIMEOUT ${memcheck_ctest_timeout} RUN_SERIAL TRUE)
  endif()
endfunction()
