/* QEMU mps2-an386 (Cortex-M4F). The 4 MiB ZBT SSRAM at 0x0 serves as flash
   (the vector table sits at reset VTOR = 0); RAM is the SSRAM at 0x20000000.
   Flash: vectors, code, constant tables (.rodata), initialisers of .data.
   RAM:   .data, .bss (controller histories), heap end marker, stack at the top. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(Reset_Handler)
_estack = ORIGIN(RAM) + LENGTH(RAM);

SECTIONS
{
  .text : {
    KEEP(*(.isr_vector))
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init)) KEEP(*(.fini))
    . = ALIGN(4);
  } > FLASH
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*) __exidx_end = .; } > FLASH
  .init_array : {
    __preinit_array_start = .; KEEP(*(.preinit_array)) __preinit_array_end = .;
    __init_array_start = .; KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array)) __init_array_end = .;
    __fini_array_start = .; KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array)) __fini_array_end = .;
  } > FLASH
  .data : {
    _sdata = .; *(.data .data.*) . = ALIGN(4); _edata = .;
  } > RAM AT > FLASH
  _sidata = LOADADDR(.data);
  .bss (NOLOAD) : {
    __bss_start__ = .; *(.bss .bss.* COMMON) . = ALIGN(4); __bss_end__ = .;
  } > RAM
  end = .;
}
