/* startup_cm0.c — reset and fault entry of the Cortex-M0 images (QEMU -M microbit, nRF51).
 *
 * Reset copies initialised data from flash, zeroes .bss, runs static constructors, opens
 * semihosting I/O when linked, calls main(), then exit() (semihosting SYS_EXIT through newlib's
 * rdimon in the measurement image). Any fault ends the QEMU run with a semihosting "internal error"
 * exit, so a crash fails the measurement instead of hanging it. Plain C: ARMv6-M has no Thumb-2 for
 * the M4F's startup.S.
 */
#include <stdint.h>

extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
extern uint32_t __stack_top[];
int main(void);
void exit(int status);
void __libc_init_array(void);
/* rdimon's semihosting I/O (the measurement image); absent, hence weak, in the size image. */
void initialise_monitor_handles(void) __attribute__((weak));

/* -nostartfiles leaves out crti.o: empty _init/_fini for __libc_init_array and exit. */
void _init(void) {}
void _fini(void) {}

void Reset_Handler(void) {
  const uint32_t* from = __data_load;
  for (uint32_t* to = __data_start; to < __data_end;) *to++ = *from++;
  for (uint32_t* to = __bss_start; to < __bss_end;) *to++ = 0;
  __libc_init_array();
  if (initialise_monitor_handles) initialise_monitor_handles();
  exit(main());
  for (;;) {
  }
}

void Fault_Handler(void) {
  register uint32_t op __asm__("r0") = 0x18;        /* SYS_EXIT */
  register uint32_t reason __asm__("r1") = 0x20024; /* ADP_Stopped_InternalError */
  __asm__ volatile("bkpt 0xAB" : : "r"(op), "r"(reason));
  for (;;) {
  }
}

typedef void (*Handler)(void);
__attribute__((section(".isr_vector"), used)) const Handler vector_table[16] = {
    (Handler)__stack_top,
    Reset_Handler,
    Fault_Handler /* NMI */,
    Fault_Handler /* HardFault */,
    0,
    0,
    0,
    0,
    0,
    0,
    0,
    Fault_Handler /* SVCall */,
    0,
    0,
    Fault_Handler /* PendSV */,
    Fault_Handler /* SysTick: polled, never enabled as an interrupt */};
