/* mps2.ld — memory layout of attsim's bare-metal images for qemu's Arm MPS2 boards
 * (mps2-an385 Cortex-M3, mps2-an386 Cortex-M4F, mps2-an500 Cortex-M7) and for build-only targets.
 *
 * Code and read-only data from 0x00000000 (FLASH: the boards' code SRAM, loaded by qemu's -kernel);
 * data, bss and the stack in RAM from 0x00200000. No heap: attsim never allocates and nothing here
 * provides sbrk. Symbols used by startup.c: __data_load/__data_start/__data_end, __bss_start/__bss_end,
 * __init_array_start/__init_array_end, __stack_limit/__stack_top.
 */
ENTRY(Reset_Handler)

__stack_size = DEFINED(__stack_size) ? __stack_size : 16K;   /* [bytes] main stack */

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 2M
  RAM   (rwx) : ORIGIN = 0x00200000, LENGTH = 2M
}

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH

  .text : {
    *(.text .text.* .gnu.linkonce.t.*)
    *(.glue_7 .glue_7t .vfp11_veneer .v4_bx)
  } > FLASH

  .rodata : ALIGN(4) { *(.rodata .rodata.* .gnu.linkonce.r.*) } > FLASH

  /* Unwind tables: only present if some object was built with exceptions (the image check forbids it). */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .init_array : ALIGN(4) {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data : ALIGN(4) {
    __data_start = .;
    *(.data .data.* .gnu.linkonce.d.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4) {
    __bss_start = .;
    *(.bss .bss.* .gnu.linkonce.b.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) : ALIGN(8) {
    __stack_limit = .;
    . += __stack_size;
    __stack_top = .;
  } > RAM

  /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) }
}
