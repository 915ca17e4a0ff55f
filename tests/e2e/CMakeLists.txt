# End-to-end tests over a real vcan0 (native, or inside the sandbox's guest kernel): the
# firmware and stiffis-hostsim as separate processes, can-utils as an independent client.
# Registered with stiffis_add_vcan_test() (label vcan), so they run in CI, never skipped: a
# missing piece stops the configure instead of dropping the tests.

# The helpers themselves, on fake summaries (no bus): a missing key, an empty value or a
# non-number must fail a test, good values must pass.
add_test(NAME e2e_lib_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e_lib_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e_lib_test PROPERTIES LABELS unit)

if(NOT COMMAND stiffis_add_vcan_test)
  message(FATAL_ERROR "tests/e2e: stiffis_add_vcan_test() is not defined (hostsim/vcan/vcan_test.cmake)")
endif()
if(NOT TARGET stiffis-hostsim OR NOT TARGET stiffis-firmware)
  message(FATAL_ERROR "tests/e2e: stiffis-hostsim or stiffis-firmware is not built")
endif()
# 600 s: e2e_faults repeats a run the host made void up to twice, which took 228 s on a loaded
# 2-core host; a test that hangs still ends well within CI's budget.
foreach(test ten_thousand faults stale reload link_down_up can_utils foreign garbage)
  stiffis_add_vcan_test(e2e_${test} TIMING TIMEOUT 600
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_${test}.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
endforeach()
# The same at 1 kHz where the guest reaches it: natively and under KVM. Under QEMU's TCG the
# firmware tops out near 700 samples/s (the engine alone costs ~0.5 ms of emulated CPU per
# sample) and under user-mode Linux near 600 (a ptrace round trip per syscall), so there a
# 1 kHz run would measure the emulator, not the firmware.
if(STIFFIS_VCAN_MODE_DETECTED MATCHES "^(native|qemu-kvm)$")
  stiffis_add_vcan_test(e2e_ten_thousand_1khz TIMING
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_ten_thousand.sh ${CMAKE_BINARY_DIR}/bin
            ${PROJECT_SOURCE_DIR} 1000)
endif()
# The bus paths of both programs under ASan + UBSan in one guest boot, correctness only (every
# fault, garbage, reloads, SIGUSR1, link down/up; see the script): in the sanitizer build only,
# where under QEMU's TCG the timing-bound tests above are not registered.
if(STIFFIS_SANITIZE)
  stiffis_add_vcan_test(e2e_sanitized TIMEOUT 600
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_sanitized.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
endif()
