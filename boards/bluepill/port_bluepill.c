/* port_bluepill.c - STM32F103 "Blue Pill": USART1 on PA9 (TX) and PA10 (RX)
 * at 115200 8N1, register level. Received bytes come in by the USART1
 * interrupt (IRQ 37, on RXNE), into the ring of rx_ring.h; sending waits on
 * TXE. The green LED is on PC13, lit when the pin is low.
 *
 * Clock tree: a real Blue Pill has an 8 MHz crystal; port_init starts it
 * (HSE), runs the PLL at x9 for 72 MHz (flash at 2 wait states, APB1 at
 * 36 MHz) and sets the baud divisor for 72 MHz. Each ready flag is waited on
 * for a bounded time only: where the crystal does not start (or under QEMU,
 * whose RCC reads back 0) the chip stays on its 8 MHz internal oscillator and
 * the divisor is set for 8 MHz instead, so the line works either way. */
#include <stdint.h>
#include "board_uart.h"
#include "nvic.h"
#include "port.h"
#include "rx_ring.h"
#include "systick.h"

#define REG(a) (*(volatile uint32_t *)(a))
#define RCC_CR REG(0x40021000u)
#define RCC_CFGR REG(0x40021004u)
#define RCC_APB2ENR REG(0x40021018u)
#define FLASH_ACR REG(0x40022000u)
#define GPIOA_CRH REG(0x40010804u)
#define GPIOC_CRH REG(0x40011004u)
#define GPIOC_BSRR REG(0x40011010u)
#define LED_PIN 13u
#define USART1 0x40013800u
#define USART_SR REG(USART1 + 0x0u)
#define USART_DR REG(USART1 + 0x4u)
#define USART_BRR REG(USART1 + 0x8u)
#define USART_CR1 REG(USART1 + 0xCu)

#define CR_HSEON (1u << 16)
#define CR_HSERDY (1u << 17)
#define CR_PLLON (1u << 24)
#define CR_PLLRDY (1u << 25)
#define SR_ORE (1u << 3) /* a byte came while DR was still full: lost */
#define SR_RXNE (1u << 5)
#define CR1_RXNEIE (1u << 5)
#define SR_TXE (1u << 7)
#define READY_TRIES 100000u

static uint32_t clock_hz = 8000000u;

static int wait_set(uint32_t bit)
{
    uint32_t n;
    for (n = 0; n < READY_TRIES; n++)
        if (RCC_CR & bit)
            return 1;
    return 0;
}

/* HSE 8 MHz x 9 = 72 MHz on the PLL, if the crystal starts. */
static void clock_72mhz(void)
{
    RCC_CR |= CR_HSEON;
    if (!wait_set(CR_HSERDY))
        return;
    FLASH_ACR = 0x12u;                         /* prefetch on, 2 wait states */
    RCC_CFGR = (7u << 18) | (1u << 16) | (4u << 8); /* PLL x9 from HSE, APB1 /2 */
    RCC_CR |= CR_PLLON;
    if (!wait_set(CR_PLLRDY))
        return;
    RCC_CFGR |= 2u; /* system clock from the PLL */
    clock_hz = 72000000u;
}

void port_init(void)
{
    clock_72mhz();
    RCC_APB2ENR |= (1u << 14) | (1u << 4) | (1u << 2); /* USART1, GPIOC, GPIOA */
    /* PA9: alternate push-pull, 50 MHz (0xB); PA10: floating input (0x4). */
    GPIOA_CRH = (GPIOA_CRH & ~0xFF0u) | (0xBu << 4) | (0x4u << 8);
    /* PC13 high (the LED dark), then a push-pull output at 2 MHz (0x2). */
    GPIOC_BSRR = 1u << LED_PIN;
    GPIOC_CRH = (GPIOC_CRH & ~(0xFu << 20)) | (0x2u << 20);
    USART_BRR = (clock_hz + 115200u / 2u) / 115200u;
    USART_CR1 = (1u << 13) | CR1_RXNEIE | (1u << 3) | (1u << 2); /* UE, TE, RE */
    nvic_enable_uart_irq();
    systick_start();
}

/* The one byte DR holds into the ring. Reading SR, then DR, also clears an
 * overrun, which raises this interrupt too. */
void board_uart_irq(void)
{
    uint32_t sr = USART_SR;
    if (sr & (SR_RXNE | SR_ORE))
        rx_ring_put((uint8_t)USART_DR, (sr & SR_ORE) != 0);
}

void board_uart_tx(char c)
{
    while (!(USART_SR & SR_TXE))
        ;
    USART_DR = (uint8_t)c;
}

uint32_t port_clock_hz(void)
{
    return clock_hz;
}

void port_led(bool on)
{
    GPIOC_BSRR = on ? 1u << (LED_PIN + 16u) : 1u << LED_PIN; /* reset: low, lit */
}
