/* Start-up hooks (pide_board.h) for an image that runs under a semihosting
 * host, such as QEMU with -semihosting-config enable=on. Linked with
 * --specs=rdimon.specs (pide_board_image(... SEMIHOSTING)).
 *
 *   pide_board_init                  opens stdin/stdout/stderr on the host (librdimon)
 *   pide_board_exit(status)          exit(status): the host's exit status (QEMU: status mod 256)
 *   pide_board_unexpected_exception  writes "unexpected <name> exception" (SYS_WRITE0) and stops
 *                                    the host with SYS_EXIT, reason run-time error, so a fault
 *                                    fails the run instead of hanging it
 *
 * A board without a debugger attached must not link this file: bkpt 0xab
 * then raises a HardFault (or halts the core). */
#include <stdint.h>
#include <stdlib.h>

#include "pide_board.h"

void initialise_monitor_handles(void);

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

void pide_board_init(void) { initialise_monitor_handles(); }

void pide_board_exit(int status) { exit(status); }

static const char* exception_name(uint32_t number) {
    static const char* const names[16] = {
        "thread-mode", "Reset",    "NMI",      "HardFault", "MemManage",    "BusFault", "UsageFault", "reserved",
        "reserved",    "reserved", "reserved", "SVCall",    "DebugMonitor", "reserved", "PendSV",     "SysTick",
    };
    return number < 16u ? names[number] : "device interrupt";
}

void pide_board_unexpected_exception(uint32_t number) {
    char message[64] = "unexpected ";
    char* out = message + 11;
    for (const char* in = exception_name(number); *in != '\0'; ++in) *out++ = *in;
    if (number >= 16u) {
        char digits[4];
        int count = 0;
        uint32_t irq = number - 16u;
        do {
            digits[count++] = (char)('0' + irq % 10u);
            irq /= 10u;
        } while (irq != 0u && count < 4);
        *out++ = ' ';
        while (count > 0) *out++ = digits[--count];
    }
    for (const char* in = " exception\n"; *in != '\0'; ++in) *out++ = *in;
    *out = '\0';
    semihost(kSemihostWrite0, message);
    semihost(kSemihostExit, (const void*)(uintptr_t)kStoppedRunTimeError);
    for (;;) {}
}
