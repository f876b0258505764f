/* startup.c — reset, vector table, semihosting exit and the SysTick counter for QEMU's mps2-an386.
 * See wolfpack_fw.h for the API and mps2_an386.ld for the memory map. Linked with
 * `--specs=rdimon.specs -nostartfiles` (newlib with semihosting, but none of its start files). */
#include "wolfpack_fw.h"

#include <stdint.h>
#include <stdio.h>

int main(void);
void __libc_init_array(void);
void initialise_monitor_handles(void);

extern uint32_t __stack_top;
extern uint32_t __data_load, __data_start, __data_end, __bss_start__, __bss_end__;

/* crtbegin.o (skipped by -nostartfiles) would define these: __libc_init_array calls _init, C++ static
 * destructors register against __dso_handle. Nothing to run here: the init arrays do the work. */
void _init(void) {}
void _fini(void) {}
void *__dso_handle = 0;

/* --- semihosting --------------------------------------------------------------------------- */
enum { kSysWrite0 = 0x04, kSysExitExtended = 0x20, kAdpStoppedApplicationExit = 0x20026 };

static uint32_t semihost(uint32_t op, const void *arg) {
  register uint32_t r0 __asm__("r0") = op;
  register const void *r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void wolfpack_fw_exit(int code) {
  /* A32/T32 SYS_EXIT carries no status; SYS_EXIT_EXTENDED (semihosting v2, QEMU >= 5) does. */
  const uint32_t block[2] = {kAdpStoppedApplicationExit, (uint32_t)code};
  fflush(stdout);
  fflush(stderr);
  for (;;) semihost(kSysExitExtended, block);
}

/* --- SysTick counter ----------------------------------------------------------------------- */
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define SYST_CSR_ENABLE 1u
#define SYST_CSR_CLKSOURCE_CPU 4u

void wolfpack_fw_counter_start(void) {
  SYST_CSR = 0;
  SYST_RVR = WOLFPACK_FW_TICK_MASK; /* period 2^24 ticks: the values MASK, MASK-1, ..., 0 */
  SYST_CVR = 0;                     /* any write clears it; the next tick reloads */
  SYST_CSR = SYST_CSR_ENABLE | SYST_CSR_CLKSOURCE_CPU;
}

/* SysTick counts down through all 2^24 values, so MASK - CVR counts up modulo 2^24 with no gap. */
uint32_t wolfpack_fw_ticks(void) { return WOLFPACK_FW_TICK_MASK - SYST_CVR; }

/* --- stack high-water mark ------------------------------------------------------------------ */
#define STACK_REGION (64u * 1024u) /* mps2_an386.ld keeps the top 64 KB of RAM for the stack */
#define STACK_PAINT 0xC0FFEE11u

static uint32_t *stack_bottom(void) { return (uint32_t *)((uintptr_t)&__stack_top - STACK_REGION); }

uintptr_t __attribute__((noinline)) wolfpack_fw_stack_paint(void) {
  uintptr_t sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  /* 64 bytes of margin: this function's own frame lies below the caller's stack pointer. */
  for (volatile uint32_t *w = stack_bottom(); (uintptr_t)w < sp - 64u; ++w) *w = STACK_PAINT;
  return sp;
}

uintptr_t wolfpack_fw_stack_deepest(void) {
  const volatile uint32_t *w = stack_bottom();
  while (*w == STACK_PAINT) ++w;
  return (uintptr_t)w;
}

/* --- faults -------------------------------------------------------------------------------- */
static void Fault_Handler(void) {
  semihost(kSysWrite0, "wolfpack_fw: fault exception (HardFault/MemManage/BusFault/UsageFault/NMI)\n");
  wolfpack_fw_exit(3);
}

/* --- reset --------------------------------------------------------------------------------- */
static void __attribute__((noreturn, used)) start_c(void) {
  /* Integer-only loops (no memcpy: keep this independent of the library until .data is valid). */
  volatile uint32_t *src = &__data_load;
  for (volatile uint32_t *dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (volatile uint32_t *dst = &__bss_start__; dst < &__bss_end__;) *dst++ = 0u;
  initialise_monitor_handles(); /* before constructors, which may print */
  __libc_init_array();
  wolfpack_fw_exit(main());
}

/* Naked so that no compiler-generated code (which may use FPU registers) runs before CPACR grants
 * access to CP10/CP11 (bits 20-23); the DSB/ISB make the change visible to the next instruction. */
void __attribute__((naked, noreturn)) Reset_Handler(void) {
  __asm__ volatile(
      "ldr r0, =0xE000ED88   \n" /* CPACR */
      "ldr r1, [r0]          \n"
      "orr r1, r1, #0xF00000 \n"
      "str r1, [r0]          \n"
      "dsb                   \n"
      "isb                   \n"
      "b start_c             \n");
}

/* Cortex-M vector table: initial SP, then the 15 system exceptions (no external IRQs are used). */
typedef void (*Vector)(void);
__attribute__((section(".isr_vector"), used)) static const Vector vectors[16] = {
    (Vector)(uintptr_t)&__stack_top,
    Reset_Handler,
    Fault_Handler, /* NMI */
    Fault_Handler, /* HardFault */
    Fault_Handler, /* MemManage */
    Fault_Handler, /* BusFault */
    Fault_Handler, /* UsageFault */
    0, 0, 0, 0,    /* reserved */
    0,             /* SVCall: unused */
    0,             /* DebugMonitor: unused */
    0,             /* reserved */
    0,             /* PendSV: unused */
    0,             /* SysTick: polled, its interrupt stays off */
};
