/* semihosting.c — the two semihosting calls attsim's bare-metal images need (see semihosting.h). */
#include "attsim_baremetal/semihosting.h"

#include <stdint.h>

enum {
  SYS_WRITE0 = 0x04,                     /* write a NUL-terminated string */
  SYS_EXIT_EXTENDED = 0x20,              /* exit with a status code */
  ADP_STOPPED_APPLICATION_EXIT = 0x20026 /* reason code: the application exited */
};

/* One semihosting call: r0 = op, r1 = arg; returns r0. */
static uintptr_t semihosting_call(uintptr_t op, uintptr_t arg) {
  register uintptr_t r0 __asm__("r0") = op;
  register uintptr_t r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void semihosting_write0(const char* text) { (void)semihosting_call(SYS_WRITE0, (uintptr_t)text); }

void semihosting_exit(int status) {
  const uintptr_t block[2] = {ADP_STOPPED_APPLICATION_EXIT, (uintptr_t)(intptr_t)status};
  (void)semihosting_call(SYS_EXIT_EXTENDED, (uintptr_t)block);
  for (;;) {
  }
}
