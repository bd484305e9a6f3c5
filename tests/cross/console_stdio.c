/* console_stdio.c — console.h over the C library's stdout (Linux targets). */
#include "console.h"

#include <stdio.h>

void console_write(const char* text) {
  fputs(text, stdout);
  fflush(stdout);
}
