/* crt_avr.c - what AVR boards add to avr-libc's start-up: the watchdog off,
 * stack painting before main, Timer1 as the cycle counter, and an exit that
 * simavr sees. */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdint.h>
#include "port.h"
#include "stack_paint.h"

extern uint8_t __bss_end;
void avr_wdt_off(void) __attribute__((naked, used, section(".init3")));
void avr_paint(void) __attribute__((naked, used, section(".init8")));

/* First thing after the stack is set up: the watchdog off. A watchdog reset
 * leaves it running at its shortest period, 16 ms (WDRF in MCUSR holds WDE
 * on until it is cleared), and a bootloader may start the firmware without
 * turning it off: optiboot does after its timeout or an upload, and
 * Debian's build of it for the Uno cannot (its jump to the application, the
 * image's last 20 bytes, lies past the end of the flash), so the firmware
 * would restart every 16 ms. */
void avr_wdt_off(void)
{
    /* avr-libc's wdt_disable without its interrupt save: none are on yet.
     * WDE clears within 4 cycles of setting WDCE with it. */
    MCUSR = 0;
    WDTCSR = _BV(WDCE) | _BV(WDE);
    WDTCSR = 0;
}

/* Runs after .data and .bss are set up, before main. */
void avr_paint(void)
{
    stack_paint(&__bss_end, (uint8_t *)RAMEND + 1);
}

static volatile uint32_t t1_wraps;

ISR(TIMER1_OVF_vect)
{
    t1_wraps++;
}

/* Timer1 free-running at the core clock, its overflows counted. */
void avr_cycles_start(void)
{
    TCCR1A = 0;
    TCCR1B = _BV(CS10);
    TIMSK1 = _BV(TOIE1);
    sei();
}

uint64_t port_cycles(void)
{
    uint32_t w;
    uint16_t t;
    uint8_t sreg = SREG;
    cli();
    t = TCNT1;
    w = t1_wraps;
    if ((TIFR1 & _BV(TOV1)) && t < 0x8000u)
        w++; /* an overflow is pending that the ISR has not counted yet */
    SREG = sreg;
    return ((uint64_t)w << 16) | t;
}

/* The status goes to GPIOR0; sleeping with interrupts off ends simavr (and
 * halts a real chip). */
void port_exit(int status)
{
    GPIOR0 = (uint8_t)status;
    cli();
    set_sleep_mode(SLEEP_MODE_PWR_DOWN);
    sleep_enable();
    for (;;)
        sleep_cpu();
}

/* avr-libc's start-up calls exit(main()); on AVR that must end as port_exit
 * does, so simavr stops and sees the status. */
void exit(int status) __attribute__((noreturn));
void exit(int status)
{
    port_exit(status);
}
