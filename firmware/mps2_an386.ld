/* Linker script for QEMU's mps2-an386 (ARM MPS2 FPGA image AN386, Cortex-M4F).
 * Memory map (QEMU hw/arm/mps2.c, ARM AN386 application note):
 *   0x00000000 .. 0x003fffff  ZBT SSRAM1, 4 MB: code ("flash" here; QEMU loads the ELF into it)
 *   0x20000000 .. 0x203fffff  ZBT SSRAM2&3, 4 MB: data, bss, heap, stack
 * The stack starts at the top of RAM and grows down; the heap (newlib _sbrk) grows up from `end`. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

__stack_top = ORIGIN(RAM) + LENGTH(RAM);
/* _sbrk refuses to grow the heap past this (leaves 64 KB for the stack). */
__heap_limit = __stack_top - 64K;

SECTIONS
{
  .text :
  {
    KEEP(*(.isr_vector))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    __fini_array_start = .;
    KEEP(*(SORT(.fini_array.*)))
    KEEP(*(.fini_array))
    __fini_array_end = .;
    . = ALIGN(4);
  } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  . = ALIGN(4);
  __data_load = .;
  .data : AT(__data_load)
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM

  .bss (NOLOAD) :
  {
    __bss_start__ = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end__ = .;
  } > RAM

  end = .;
  _end = .;
}
