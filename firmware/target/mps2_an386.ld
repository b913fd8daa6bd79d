/* Memory map of the QEMU mps2-an386 board (Cortex-M4F) for the firmware examples.
 *
 *   0x00000000  CODE_SSRAM  4 MiB  read-only image: vector table (fetched at
 *                                  reset, VTOR = 0), code, constant tables,
 *                                  constructor lists, initial values of .data
 *   0x20000000  DATA_SSRAM  4 MiB  .data | .bss | heap ->   ...   <- stack
 *
 * Symbols for startup.c:  __pide_data_load / __pide_data_start / __pide_data_end,
 * __pide_bss_start / __pide_bss_end, __pide_stack_top.  Guards: the heap may grow
 * from `end` up to __pide_heap_limit, the stack keeps at least PIDE_STACK_BYTES
 * below __pide_stack_top; the link fails if the static data leave no room.
 * newlib reads `end` (heap start) and the __*_array_* constructor lists. */

PIDE_STACK_BYTES = 64K;

MEMORY
{
  CODE_SSRAM (rx)  : ORIGIN = 0x00000000, LENGTH = 0x00400000
  DATA_SSRAM (rwx) : ORIGIN = 0x20000000, LENGTH = 0x00400000
}

ENTRY(pide_reset)

__pide_stack_top = ORIGIN(DATA_SSRAM) + LENGTH(DATA_SSRAM);
__pide_stack_floor = __pide_stack_top - PIDE_STACK_BYTES;

SECTIONS
{
  .vectors ORIGIN(CODE_SSRAM) : {
    KEEP(*(.pide_vectors))
  } > CODE_SSRAM

  .text : ALIGN(4) {
    *(.text .text.*)
    KEEP(*(.init))
    KEEP(*(.fini))
  } > CODE_SSRAM

  .rodata : ALIGN(4) {
    *(.rodata .rodata.*)
  } > CODE_SSRAM

  .ARM.exidx : ALIGN(4) {
    __exidx_start = .;
    *(.ARM.exidx .ARM.exidx.* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > CODE_SSRAM

  .ctor_lists : ALIGN(4) {
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT_BY_INIT_PRIORITY(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    __fini_array_start = .;
    KEEP(*(SORT_BY_INIT_PRIORITY(.fini_array.*)))
    KEEP(*(.fini_array))
    __fini_array_end = .;
  } > CODE_SSRAM

  .data : ALIGN(4) {
    __pide_data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __pide_data_end = .;
  } > DATA_SSRAM AT > CODE_SSRAM
  __pide_data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4) {
    __pide_bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __pide_bss_end = .;
  } > DATA_SSRAM

  end = ALIGN(__pide_bss_end, 8);
  __pide_heap_limit = __pide_stack_floor;
  ASSERT(end <= __pide_heap_limit, "mps2_an386.ld: .data + .bss leave less than PIDE_STACK_BYTES for the stack")
}
