/* attsim_baremetal/semihosting.h — Arm semihosting output and exit for bare-metal images under qemu
 * (qemu-system-arm ... -semihosting-config enable=on,target=native) or a debug probe.
 *
 * Each call is a `bkpt 0xAB` with r0 = operation, r1 = argument (Arm semihosting specification 2.0).
 * Without a debugger or emulator attached the breakpoint faults: use these only in test images. */
#ifndef ATTSIM_BAREMETAL_SEMIHOSTING_H
#define ATTSIM_BAREMETAL_SEMIHOSTING_H

#ifdef __cplusplus
extern "C" {
#endif

/* Writes a NUL-terminated string to the host's console (SYS_WRITE0). */
void semihosting_write0(const char* text);

/* Ends the program with an exit status the host sees (SYS_EXIT_EXTENDED; qemu exits with it). */
__attribute__((noreturn)) void semihosting_exit(int status);

#ifdef __cplusplus
}
#endif

#endif /* ATTSIM_BAREMETAL_SEMIHOSTING_H */
