/* Board-neutral memory layout of a Cortex-M image (start-up: cortex_m_startup.c).
 *
 * The board's memory map comes from symbols given to the link, e.g.
 *   -Wl,--defsym=PIDE_FLASH_ORIGIN=0x08000000 -Wl,--defsym=PIDE_FLASH_LENGTH=1M
 *   -Wl,--defsym=PIDE_RAM_ORIGIN=0x20000000   -Wl,--defsym=PIDE_RAM_LENGTH=128K
 *   [-Wl,--defsym=PIDE_STACK_BYTES=8K]        (default 4K)
 * (pide_board_image() in pide_board.cmake passes them):
 *
 *   FLASH  PIDE_FLASH_ORIGIN  read-only image: vector table (core entries, then
 *                             the board's device entries), code, constant
 *                             tables, constructor lists, initial values of .data
 *   RAM    PIDE_RAM_ORIGIN    .data | .bss | heap ->   ...   <- stack (initial SP = end of RAM)
 *
 * Symbols for the start-up: __pide_data_load / __pide_data_start / __pide_data_end,
 * __pide_bss_start / __pide_bss_end, __pide_stack_top. Guards: the heap may grow
 * from `end` up to __pide_heap_limit, the stack keeps at least PIDE_STACK_BYTES
 * below __pide_stack_top; the link fails if the static data leave no room.
 * newlib reads `end` (heap start) and the __*_array_* constructor lists. */

ASSERT(DEFINED(PIDE_FLASH_ORIGIN), "cortex_m.ld: give the board's flash start, -Wl,--defsym=PIDE_FLASH_ORIGIN=<address>")
ASSERT(DEFINED(PIDE_FLASH_LENGTH), "cortex_m.ld: give the board's flash size, -Wl,--defsym=PIDE_FLASH_LENGTH=<bytes>")
ASSERT(DEFINED(PIDE_RAM_ORIGIN), "cortex_m.ld: give the board's RAM start, -Wl,--defsym=PIDE_RAM_ORIGIN=<address>")
ASSERT(DEFINED(PIDE_RAM_LENGTH), "cortex_m.ld: give the board's RAM size, -Wl,--defsym=PIDE_RAM_LENGTH=<bytes>")

PIDE_STACK_BYTES = DEFINED(PIDE_STACK_BYTES) ? PIDE_STACK_BYTES : 4K;

MEMORY
{
  FLASH (rx)  : ORIGIN = PIDE_FLASH_ORIGIN, LENGTH = PIDE_FLASH_LENGTH
  RAM   (rwx) : ORIGIN = PIDE_RAM_ORIGIN, LENGTH = PIDE_RAM_LENGTH
}

ENTRY(Reset_Handler)

__pide_stack_top = ORIGIN(RAM) + LENGTH(RAM);
__pide_stack_floor = __pide_stack_top - PIDE_STACK_BYTES;

SECTIONS
{
  .vectors ORIGIN(FLASH) : {
    KEEP(*(.pide_vectors))
    KEEP(*(.pide_device_vectors))
  } > FLASH

  .text : ALIGN(4) {
    *(.text .text.*)
    KEEP(*(.init))
    KEEP(*(.fini))
  } > FLASH

  .rodata : ALIGN(4) {
    *(.rodata .rodata.*)
  } > FLASH

  .ARM.exidx : ALIGN(4) {
    __exidx_start = .;
    *(.ARM.exidx .ARM.exidx.* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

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
  } > FLASH

  .data : ALIGN(4) {
    __pide_data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __pide_data_end = .;
  } > RAM AT > FLASH
  __pide_data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4) {
    __pide_bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __pide_bss_end = .;
  } > RAM

  end = ALIGN(__pide_bss_end, 8);
  __pide_heap_limit = __pide_stack_floor;
  ASSERT(SIZEOF(.vectors) >= 64, "cortex_m.ld: no vector table (.pide_vectors): link cortex_m_startup.c")
  ASSERT(end <= __pide_heap_limit, "cortex_m.ld: .data + .bss leave less than PIDE_STACK_BYTES for the stack")
}
