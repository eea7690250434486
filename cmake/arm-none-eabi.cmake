# Cross-compiles the core for the VEX V5 brain (ARM Cortex-A9 with NEON, hard-float ABI) with
# Debian's gcc-arm-none-eabi and libstdc++-arm-none-eabi-newlib. Only the static library is built.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(TREAD_ARM_FLAGS "-mcpu=cortex-a9 -mfpu=neon -mfloat-abi=hard -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${TREAD_ARM_FLAGS}")
set(CMAKE_C_FLAGS_INIT "${TREAD_ARM_FLAGS}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
