/* startup.c — reset and exception vectors of attsim's bare-metal images (Armv6-M, Armv7-M, Armv7E-M).
 *
 * Reset_Handler enables the FPU when the build uses one, copies .data from flash, zeroes .bss, runs the
 * C++ constructors (.init_array), calls main() and ends the program through semihosting with main's
 * return value as exit status. Every other exception is a weak alias of Default_Handler, which reports
 * the exception number and exits with status 128 + number; an image may define its own handler with
 * the same name (e.g. SysTick_Handler). Linker-script symbols: mps2.ld. */
#include <stdint.h>

#include "attsim_baremetal/semihosting.h"

extern uint32_t __data_load[], __data_start[], __data_end[];
extern uint32_t __bss_start[], __bss_end[];
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);
extern uint32_t __stack_top[];

int main(void);

void Reset_Handler(void);
void Default_Handler(void);
void NMI_Handler(void) __attribute__((weak, alias("Default_Handler")));
void HardFault_Handler(void) __attribute__((weak, alias("Default_Handler")));
void MemManage_Handler(void) __attribute__((weak, alias("Default_Handler")));
void BusFault_Handler(void) __attribute__((weak, alias("Default_Handler")));
void UsageFault_Handler(void) __attribute__((weak, alias("Default_Handler")));
void SVC_Handler(void) __attribute__((weak, alias("Default_Handler")));
void DebugMon_Handler(void) __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler(void) __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler(void) __attribute__((weak, alias("Default_Handler")));

typedef void (*vector_t)(void);

/* The Cortex-M vector table: initial stack pointer, then the 15 system exception handlers. */
__attribute__((section(".isr_vector"), used)) const vector_t attsim_vector_table[16] = {
    (vector_t)(uintptr_t)__stack_top,
    Reset_Handler,
    NMI_Handler,
    HardFault_Handler,
    MemManage_Handler,
    BusFault_Handler,
    UsageFault_Handler,
    0,
    0,
    0,
    0,
    SVC_Handler,
    DebugMon_Handler,
    0,
    PendSV_Handler,
    SysTick_Handler,
};

void Reset_Handler(void) {
#if defined(__ARM_FP)
  /* CPACR (0xE000ED88): full access to coprocessors 10 and 11, the FPU, before any FP instruction. */
  volatile uint32_t* const cpacr = (volatile uint32_t*)0xE000ED88u;
  *cpacr |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
  for (uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0u;
  for (void (**ctor)(void) = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  semihosting_exit(main());
}

void Default_Handler(void) {
  uint32_t ipsr;
  __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
  const uint32_t number = ipsr & 0x1FFu;
  char text[] = "attsim-baremetal: unexpected exception 000\n";
  char* digits = text + sizeof(text) - 5; /* the three digits before "\n" */
  digits[0] = (char)('0' + number / 100u % 10u);
  digits[1] = (char)('0' + number / 10u % 10u);
  digits[2] = (char)('0' + number % 10u);
  semihosting_write0(text);
  semihosting_exit(128 + (int)number);
}
