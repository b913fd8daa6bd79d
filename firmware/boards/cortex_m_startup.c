/* Board-neutral start-up of a Cortex-M image, to be linked with cortex_m.ld
 * (-nostartfiles: this file replaces crt0, crti and crtn).
 *
 *   Reset_Handler:  enable_fpu()        CPACR: full access to CP10/CP11 (builds with an FPU),
 *                                       before any float instruction
 *                   use_vector_table()  VTOR <- this image's table (ARMv7-M and later)
 *                   init_data()         .data <- its initial values in flash
 *                   zero_bss()          .bss  <- 0
 *                   pide_board_init()   hook (pide_board.h)
 *                   C++ constructors (__libc_init_array), main()
 *                   pide_board_exit(status of main)
 *
 * Vector table at the flash origin (the section order is fixed by cortex_m.ld):
 *
 *   .pide_vectors         words 0..15: initial SP = end of RAM, the core exceptions
 *   .pide_device_vectors  words 16..:  device interrupts, an array the board provides
 *                                      (none: the image enables no device interrupt)
 *
 * Every core handler except Reset_Handler is a weak alias of
 * pide_default_handler, which hands the exception number (IPSR) to the hook
 * pide_board_unexpected_exception. Nothing here talks to a debugger or a
 * host; an image that runs under a semihosting host (QEMU) also links
 * semihosting.c, which defines the hooks. */
#include <stdint.h>

#include "pide_board.h"

extern uint32_t __pide_data_load[], __pide_data_start[], __pide_data_end[];
extern uint32_t __pide_bss_start[], __pide_bss_end[];
extern uint32_t __pide_stack_top[];

int main(void);
void __libc_init_array(void);
void Reset_Handler(void) __attribute__((noreturn));

#define PIDE_CORE_HANDLER(name) void name(void) __attribute__((weak, alias("pide_default_handler")))
PIDE_CORE_HANDLER(NMI_Handler);
PIDE_CORE_HANDLER(HardFault_Handler);
PIDE_CORE_HANDLER(MemManage_Handler);
PIDE_CORE_HANDLER(BusFault_Handler);
PIDE_CORE_HANDLER(UsageFault_Handler);
PIDE_CORE_HANDLER(SVC_Handler);
PIDE_CORE_HANDLER(DebugMon_Handler);
PIDE_CORE_HANDLER(PendSV_Handler);
PIDE_CORE_HANDLER(SysTick_Handler);
#undef PIDE_CORE_HANDLER

/* ARMv7-M exception entries 0..15. */
struct pide_core_vectors {
    const void* initial_stack;
    pide_handler reset, nmi, hard_fault, memory_fault, bus_fault, usage_fault;
    pide_handler reserved_7_10[4];
    pide_handler svcall, debug_monitor, reserved_13, pendsv, systick;
};

__attribute__((used, section(".pide_vectors"))) const struct pide_core_vectors pide_core_vector_table = {
    .initial_stack = __pide_stack_top,
    .reset = Reset_Handler,
    .nmi = NMI_Handler,
    .hard_fault = HardFault_Handler,
    .memory_fault = MemManage_Handler,
    .bus_fault = BusFault_Handler,
    .usage_fault = UsageFault_Handler,
    .svcall = SVC_Handler,
    .debug_monitor = DebugMon_Handler,
    .pendsv = PendSV_Handler,
    .systick = SysTick_Handler,
};

__attribute__((weak)) void pide_board_init(void) {}

__attribute__((weak, noreturn)) void pide_board_exit(int status) {
    (void)status;
    for (;;) __asm volatile("wfi");
}

__attribute__((weak)) void pide_board_unexpected_exception(uint32_t number) {
    (void)number;
    for (;;) {}
}

void pide_default_handler(void) {
    uint32_t ipsr;
    __asm volatile("mrs %0, ipsr" : "=r"(ipsr));
    pide_board_unexpected_exception(ipsr & 0x1FFu);
    for (;;) {}
}

static void enable_fpu(void) {
#if defined(__ARM_FP)
    volatile uint32_t* const coprocessor_access = (volatile uint32_t*)0xE000ED88u;
    *coprocessor_access |= (3u << 20) | (3u << 22);
    __asm volatile("dsb\n\tisb" ::: "memory");
#endif
}

static void use_vector_table(void) {
#if defined(__ARM_ARCH_7M__) || defined(__ARM_ARCH_7EM__) || defined(__ARM_ARCH_8M_MAIN__)
    volatile uint32_t* const vector_table_offset = (volatile uint32_t*)0xE000ED08u;
    *vector_table_offset = (uint32_t)(uintptr_t)&pide_core_vector_table;
    __asm volatile("dsb\n\tisb" ::: "memory");
#endif
}

static void init_data(void) {
    const uint32_t* source = __pide_data_load;
    for (uint32_t* word = __pide_data_start; word != __pide_data_end; ++word) *word = *source++;
}

static void zero_bss(void) {
    for (uint32_t* word = __pide_bss_start; word != __pide_bss_end; ++word) *word = 0u;
}

void Reset_Handler(void) {
    enable_fpu();
    use_vector_table();
    init_data();
    zero_bss();
    pide_board_init();
    __libc_init_array();
    pide_board_exit(main());
}

/* Without crti/crtn __libc_init_array still calls _init; weak, so that
 * crti/crtn win in a link that keeps the start files. */
__attribute__((weak)) void _init(void) {}
__attribute__((weak)) void _fini(void) {}
