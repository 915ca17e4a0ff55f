# Bare-metal board support, one folder per architecture (cortex-m4f: the MPS2 AN386 board that
# qemu-system-arm emulates). Built only by the mcu presets.
add_subdirectory(cortex-m4f)
