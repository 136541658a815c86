/* startup.S — reset and fault entry for the Cortex-M4F measurement image (QEMU mps2-an386).
 *
 * Written for this project. Reset: enable the FPU (CPACR, before any FP instruction), copy
 * initialised data from flash, zero .bss, run static constructors, call main(), then exit()
 * (semihosting SYS_EXIT through newlib's rdimon). Any fault ends the QEMU run with a
 * semihosting "internal error" exit, so a crash fails the measurement instead of hanging it.
 */
    .syntax unified
    .cpu cortex-m4
    .fpu fpv4-sp-d16
    .thumb

    .section .isr_vector, "a", %progbits
    .align 2
    .globl vector_table
vector_table:
    .word __stack_top
    .word Reset_Handler
    .word Fault_Handler   /* NMI */
    .word Fault_Handler   /* HardFault */
    .word Fault_Handler   /* MemManage */
    .word Fault_Handler   /* BusFault */
    .word Fault_Handler   /* UsageFault */
    .word 0, 0, 0, 0
    .word Fault_Handler   /* SVCall */
    .word Fault_Handler   /* DebugMonitor */
    .word 0
    .word Fault_Handler   /* PendSV */
    .word Fault_Handler   /* SysTick: polled, never enabled as an interrupt */

    .text
    .thumb_func
    .globl Reset_Handler
    .type Reset_Handler, %function
Reset_Handler:
    ldr   r0, =0xE000ED88          /* CPACR: CP10, CP11 full access */
    ldr   r1, [r0]
    orr   r1, r1, #(0xF << 20)
    str   r1, [r0]
    dsb
    isb

    ldr   r0, =__data_load
    ldr   r1, =__data_start
    ldr   r2, =__data_end
1:  cmp   r1, r2
    ittt  lo
    ldrlo r3, [r0], #4
    strlo r3, [r1], #4
    blo   1b

    ldr   r1, =__bss_start
    ldr   r2, =__bss_end
    movs  r3, #0
2:  cmp   r1, r2
    itt   lo
    strlo r3, [r1], #4
    blo   2b

    bl    __libc_init_array
    bl    main
    bl    exit
3:  b     3b
    .size Reset_Handler, . - Reset_Handler

    /* -nostartfiles leaves out crti.o: empty _init/_fini for __libc_init_array and exit. */
    .thumb_func
    .weak _init
    .type _init, %function
_init:
    bx    lr
    .thumb_func
    .weak _fini
    .type _fini, %function
_fini:
    bx    lr

    .thumb_func
    .globl Fault_Handler
    .type Fault_Handler, %function
Fault_Handler:
    movs  r0, #0x18                /* SYS_EXIT */
    ldr   r1, =0x20024             /* ADP_Stopped_InternalError */
    bkpt  0xAB
4:  b     4b
    .size Fault_Handler, . - Fault_Handler
    .pool
