/* Reset and fault handling for the QEMU mps2-an386 examples (newlib, semihosting).
   Reset: enable the FPU (CPACR CP10/CP11) before any float instruction, copy
   .data from flash, zero .bss, open the semihosting stdio, run constructors,
   exit(main()). Any fault ends the program through semihosting SYS_EXIT, so
   QEMU exits with a non-zero status instead of hanging. */
#include <stdint.h>
#include <stdlib.h>

extern uint32_t _sidata, _sdata, _edata, __bss_start__, __bss_end__, _estack;
int main(void);
void initialise_monitor_handles(void);
void __libc_init_array(void);
void Reset_Handler(void);
void Fault_Handler(void);

__attribute__((used, section(".isr_vector"))) void (*const pide_vector_table[16])(void) = {
    (void (*)(void))&_estack, Reset_Handler,
    Fault_Handler, Fault_Handler, Fault_Handler, Fault_Handler, /* NMI, HardFault, MemManage, BusFault */
    Fault_Handler, 0, 0, 0, 0,                                  /* UsageFault, reserved */
    Fault_Handler, Fault_Handler, 0, Fault_Handler, Fault_Handler /* SVC, DebugMon, -, PendSV, SysTick */
};

void Reset_Handler(void) {
    *(volatile uint32_t*)0xE000ED88u |= 0xFu << 20;
    __asm volatile("dsb\n\tisb" ::: "memory");
    for (uint32_t *from = &_sidata, *to = &_sdata; to < &_edata;) *to++ = *from++;
    for (uint32_t* to = &__bss_start__; to < &__bss_end__;) *to++ = 0;
    initialise_monitor_handles();
    __libc_init_array();
    exit(main());
}

void Fault_Handler(void) {
    register uint32_t operation __asm("r0") = 0x18;     /* SYS_EXIT */
    register uint32_t reason __asm("r1") = 0x20023;     /* ADP_Stopped_RunTimeErrorUnknown */
    __asm volatile("bkpt 0xab" : : "r"(operation), "r"(reason) : "memory");
    for (;;) {
    }
}

/* -nostartfiles drops crti/crtn; __libc_init_array still calls _init. */
void _init(void) {}
void _fini(void) {}
