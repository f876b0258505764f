/* counter_calibration.c — checks the harness's instruction counter (wolfpack_fw.h) against loops whose
 * instruction count is known exactly: 4 nops + subs + bne = 6 instructions per iteration. Run with
 * ICOUNT (qemu -icount shift=0); fails (exit 1) when a count is off by more than two ticks. */
#include "wolfpack_fw.h"

#include <stdio.h>

#ifndef WOLFPACK_FW_ICOUNT
#error "counter_calibration needs wolfpack_add_firmware_test(... ICOUNT)"
#endif

static void loop6(uint32_t n) {
  __asm__ volatile(
      "1:                \n"
      "  nop             \n"
      "  nop             \n"
      "  nop             \n"
      "  nop             \n"
      "  subs %0, %0, #1 \n"
      "  bne 1b          \n"
      : "+r"(n)
      :
      : "cc");
}

static uint32_t measure(uint32_t n) {
  const uint32_t t0 = wolfpack_fw_ticks();
  loop6(n);
  return wolfpack_fw_instructions_since(t0);
}

int main(void) {
  /* The resolution is one tick (40 instructions) at each end, plus the few instructions around the loop. */
  const uint32_t tolerance = 2u * WOLFPACK_FW_INSTRUCTIONS_PER_TICK;
  const uint32_t counts[] = {1000u, 10000u, 100000u};
  int failures = 0;
  wolfpack_fw_counter_start();
  for (unsigned i = 0; i < sizeof counts / sizeof counts[0]; ++i) {
    const uint32_t expected = 6u * counts[i];
    for (int run = 0; run < 2; ++run) {
      const uint32_t measured = measure(counts[i]);
      const uint32_t diff = measured > expected ? measured - expected : expected - measured;
      const int ok = diff <= tolerance;
      printf("loop of %lu x 6 instructions, run %d: measured %lu instructions (expected %lu): %s\n",
             (unsigned long)counts[i], run + 1, (unsigned long)measured, (unsigned long)expected,
             ok ? "ok" : "WRONG");
      failures += !ok;
    }
  }
  return failures ? 1 : 0;
}
