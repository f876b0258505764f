/* wolfpack_fw.h — the bare-metal harness's API for programs run on QEMU's mps2-an386 (Cortex-M4F).
 *
 * What it is for: a test program cross-built by wolfpack_add_firmware_test() (cmake/WolfpackFirmware.cmake)
 * gets a vector table, a reset handler (FPU on, .data copied, .bss zeroed, static constructors run),
 * newlib's semihosting stdio (printf reaches the host's stdout) and an exit code that reaches ctest:
 * returning from main() ends QEMU with main's return value; a HardFault ends it with code 3.
 *
 * Measuring work: under `qemu-system-arm -icount shift=0` (wolfpack_add_firmware_test(... ICOUNT)) every
 * executed instruction advances virtual time by 1 ns, and SysTick, clocked by the 25 MHz processor clock,
 * ticks once per 40 instructions. So
 *
 *     wolfpack_fw_counter_start();
 *     uint32_t t0 = wolfpack_fw_ticks();
 *     for (int i = 0; i < 1000; ++i) work();
 *     uint32_t per_call = wolfpack_fw_instructions_since(t0) / 1000;
 *
 * gives instructions per call, exact to 40 instructions over the whole loop and repeatable run to run.
 *
 * WARNING
 *  - Without -icount the counter follows the host's wall clock: numbers are neither instructions nor
 *    repeatable. WOLFPACK_FW_ICOUNT is defined (to 1) only in programs built with ICOUNT.
 *  - The resolution is 40 instructions: measure loops, not single calls.
 *  - The counter is 24 bits wide (SysTick itself, no interrupt): one window must stay below 2^24 ticks,
 *    i.e. 671 million instructions; split longer runs.
 *  - Only for the target: host builds of the same source must not call these (guard with
 *    `#ifdef WOLFPACK_FIRMWARE`, which the cross-build defines).
 */
#ifndef WOLFPACK_FW_H
#define WOLFPACK_FW_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* SysTick ticks per executed instruction's worth of virtual time under -icount shift=0 on mps2-an386. */
#define WOLFPACK_FW_INSTRUCTIONS_PER_TICK 40u
#define WOLFPACK_FW_TICK_MASK 0x00FFFFFFu

/* Starts SysTick free-running on the processor clock with the full 24-bit reload (no interrupt). */
void wolfpack_fw_counter_start(void);

/* The tick counter, counting up modulo 2^24. */
uint32_t wolfpack_fw_ticks(void);

/* Ticks elapsed since `t0` (a wolfpack_fw_ticks() value), correct across one wrap-around. */
static inline uint32_t wolfpack_fw_ticks_since(uint32_t t0) {
  return (wolfpack_fw_ticks() - t0) & WOLFPACK_FW_TICK_MASK;
}

/* Executed instructions since `t0`, to within 40 (meaningful only under -icount shift=0). */
static inline uint32_t wolfpack_fw_instructions_since(uint32_t t0) {
  return wolfpack_fw_ticks_since(t0) * WOLFPACK_FW_INSTRUCTIONS_PER_TICK;
}

/* Stack high-water mark: wolfpack_fw_stack_paint() fills the free stack below the caller's frame with a
 * pattern and returns the caller's stack pointer; after the work, wolfpack_fw_stack_deepest() returns
 * the lowest address the pattern no longer holds. Their difference is the stack the work used
 * (to within a word; an interrupt in between would count too). The stack region is the top 64 KB
 * of RAM (mps2_an386.ld). */
uintptr_t wolfpack_fw_stack_paint(void);
uintptr_t wolfpack_fw_stack_deepest(void);

/* Ends the QEMU run now with `code` as its exit status (semihosting SYS_EXIT_EXTENDED). */
void wolfpack_fw_exit(int code) __attribute__((noreturn));

#ifdef __cplusplus
}
#endif

#endif /* WOLFPACK_FW_H */
