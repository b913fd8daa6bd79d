/* Start-up and exception handling of the firmware examples on QEMU mps2-an386.
 *
 *   pide_reset:  enable_fpu()    CPACR: full access to CP10/CP11, before any float code
 *                init_data()     .data <- its initial values in the image (linker symbols)
 *                zero_bss()      .bss  <- 0
 *                semihosted stdio, C++ constructors, exit(main())
 *
 * Every other exception the examples do not expect ends the run: the handler
 * writes "unexpected <name> exception" through semihosting (SYS_WRITE0) and stops
 * QEMU with SYS_EXIT (reason: run-time error), so a fault fails the test. */
#include <stdint.h>
#include <stdlib.h>

typedef void (*pide_handler)(void);

extern uint32_t __pide_data_load[], __pide_data_start[], __pide_data_end[];
extern uint32_t __pide_bss_start[], __pide_bss_end[];
extern uint32_t __pide_stack_top[];

int main(void);
void initialise_monitor_handles(void);
void __libc_init_array(void);
void pide_reset(void);

enum {
    kSemihostWrite0 = 0x04,
    kSemihostExit = 0x18,
    kStoppedRunTimeError = 0x20023,
};

static uint32_t semihost(uint32_t operation, const void* argument) {
    register uint32_t r0 __asm("r0") = operation;
    register const void* r1 __asm("r1") = argument;
    __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static void __attribute__((noreturn)) stop_on(const char* message) {
    semihost(kSemihostWrite0, message);
    semihost(kSemihostExit, (const void*)(uintptr_t)kStoppedRunTimeError);
    for (;;) {
    }
}

static void on_nmi(void) { stop_on("unexpected NMI exception\n"); }
static void on_hard_fault(void) { stop_on("unexpected HardFault exception\n"); }
static void on_memory_fault(void) { stop_on("unexpected MemManage exception\n"); }
static void on_bus_fault(void) { stop_on("unexpected BusFault exception\n"); }
static void on_usage_fault(void) { stop_on("unexpected UsageFault exception\n"); }
static void on_svcall(void) { stop_on("unexpected SVCall exception\n"); }
static void on_debug_monitor(void) { stop_on("unexpected DebugMonitor exception\n"); }
static void on_pendsv(void) { stop_on("unexpected PendSV exception\n"); }
static void on_systick(void) { stop_on("unexpected SysTick exception\n"); }

/* ARMv7-M exception entries 0..15 (no external interrupts are enabled). */
struct pide_vectors {
    const void* initial_stack;
    pide_handler reset, nmi, hard_fault, memory_fault, bus_fault, usage_fault;
    pide_handler reserved_7_10[4];
    pide_handler svcall, debug_monitor, reserved_13, pendsv, systick;
};

__attribute__((used, section(".pide_vectors"))) const struct pide_vectors pide_vector_table = {
    .initial_stack = __pide_stack_top,
    .reset = pide_reset,
    .nmi = on_nmi,
    .hard_fault = on_hard_fault,
    .memory_fault = on_memory_fault,
    .bus_fault = on_bus_fault,
    .usage_fault = on_usage_fault,
    .svcall = on_svcall,
    .debug_monitor = on_debug_monitor,
    .pendsv = on_pendsv,
    .systick = on_systick,
};

static void enable_fpu(void) {
    volatile uint32_t* const coprocessor_access = (volatile uint32_t*)0xE000ED88u;
    *coprocessor_access |= (3u << 20) | (3u << 22);
    __asm volatile("dsb\n\tisb" ::: "memory");
}

static void init_data(void) {
    const uint32_t* source = __pide_data_load;
    for (uint32_t* word = __pide_data_start; word != __pide_data_end; ++word) *word = *source++;
}

static void zero_bss(void) {
    for (uint32_t* word = __pide_bss_start; word != __pide_bss_end; ++word) *word = 0u;
}

void __attribute__((noreturn)) pide_reset(void) {
    enable_fpu();
    init_data();
    zero_bss();
    initialise_monitor_handles();
    __libc_init_array();
    exit(main());
}

/* Linked with -nostartfiles: no crti/crtn, but __libc_init_array calls _init. */
void _init(void) {}
void _fini(void) {}
