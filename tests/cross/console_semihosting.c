/* console_semihosting.c — console.h over Arm semihosting (attsim::baremetal). */
#include "console.h"

#include "attsim_baremetal/semihosting.h"

void console_write(const char* text) { semihosting_write0(text); }
