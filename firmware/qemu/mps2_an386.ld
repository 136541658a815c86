/* mps2_an386.ld — memory layout of QEMU's mps2-an386 (Cortex-M4F) for the measurement image.
 *
 * Written for this project. FLASH at 0x00000000 and RAM at 0x20000000, 4 MiB each. The control
 * core (the objects of libfwcore.a, plus libm's single-precision functions it calls) gets its
 * own output sections, so `size -A` reports the core's code and data apart from the harness,
 * newlib's printf and the semihosting glue.
 */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH

  .core_text : ALIGN(4)
  {
    *libfwcore.a:*(.text .text.* .rodata .rodata.*)
    *libm.a:*(.text .text.* .rodata .rodata.*)
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init))
    KEEP(*(.fini))
  } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .init_array : ALIGN(4)
  {
    PROVIDE_HIDDEN(__preinit_array_start = .);
    KEEP(*(.preinit_array*))
    PROVIDE_HIDDEN(__preinit_array_end = .);
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array*))
    PROVIDE_HIDDEN(__init_array_end = .);
    PROVIDE_HIDDEN(__fini_array_start = .);
    KEEP(*(SORT(.fini_array.*)))
    KEEP(*(.fini_array*))
    PROVIDE_HIDDEN(__fini_array_end = .);
  } > FLASH

  /* Both data sections are copied by one loop: same order and alignment in flash and RAM. */
  .core_data : ALIGN(4)
  {
    __data_start = .;
    *libfwcore.a:*(.data .data.*)
    . = ALIGN(4);
  } > RAM AT > FLASH
  __data_load = LOADADDR(.core_data);

  .data : ALIGN(4)
  {
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH

  .core_bss (NOLOAD) : ALIGN(4)
  {
    __bss_start = .;
    *libfwcore.a:*(.bss .bss.* COMMON)
    . = ALIGN(4);
  } > RAM

  .bss (NOLOAD) : ALIGN(4)
  {
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  /* newlib's _sbrk (printf's buffers in the harness) grows from `end` towards the stack. */
  .heap (NOLOAD) : ALIGN(8)
  {
    end = .;
    _end = .;
    __end__ = .;
  } > RAM

  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
}
