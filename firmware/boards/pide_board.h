/* Hooks of the board-neutral start-up (cortex_m_startup.c), for C and C++.
 *
 * The start-up defines each hook weakly with the default below; a program
 * replaces one by defining it (extern "C" in C++) in a source file of the
 * executable itself (a definition inside a static library is not pulled in,
 * since the weak one already satisfies the reference).
 *
 *   hook                              called                        default
 *   pide_board_init()                 after .data/.bss, before the  nothing
 *                                     C++ constructors and main()
 *   pide_board_exit(status)           when main() returns status    wait for interrupts forever
 *                                                                   (interrupt handlers keep running)
 *   pide_board_unexpected_exception(  by every handler the program  spin forever (a debugger sees
 *       number)                       does not define; number =     the exception in IPSR)
 *                                     IPSR (2 NMI, 3 HardFault,
 *                                     ..., 15 SysTick, 16 + n IRQ n)
 *
 * Exception handlers keep their CMSIS names (Reset_Handler, NMI_Handler,
 * HardFault_Handler, MemManage_Handler, BusFault_Handler, UsageFault_Handler,
 * SVC_Handler, DebugMon_Handler, PendSV_Handler, SysTick_Handler); all but
 * Reset_Handler are weak aliases of pide_default_handler. */
#ifndef PIDE_BOARD_H
#define PIDE_BOARD_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef void (*pide_handler)(void);

void pide_board_init(void);
void pide_board_exit(int status) __attribute__((noreturn));
void pide_board_unexpected_exception(uint32_t number);

/* Reads IPSR and calls pide_board_unexpected_exception; an entry of a device
 * vector table (section .pide_device_vectors) may point here. */
void pide_default_handler(void);

#ifdef __cplusplus
}
#endif

#endif /* PIDE_BOARD_H */
