/* console.h — where a golden checker's report goes: semihosting on bare metal (console_semihosting.c),
 * stdout on Linux (console_stdio.c). Text only: the checker formats numbers itself (golden_check.c),
 * so that no printf and no heap reach a firmware image. */
#ifndef ATTSIM_TESTS_CROSS_CONSOLE_H
#define ATTSIM_TESTS_CROSS_CONSOLE_H

/* Writes a NUL-terminated string as is. */
void console_write(const char* text);

#endif /* ATTSIM_TESTS_CROSS_CONSOLE_H */
