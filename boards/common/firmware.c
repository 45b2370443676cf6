/* firmware.c - what every board runs: the serial console of docs/protocol.md
 * (core/console/console.h). The banner and the prompt, then every byte received goes
 * to the console, which runs the SCA or the Langevin model as it is told and
 * streams their stats lines. Between two polls (an MCS each while a run
 * streams) the loop takes every byte the port's receive ring holds, so a
 * paste of up to the ring's size is never lost (port_rx_lost counts any
 * byte that was). After every poll the board's LED shows whether a
 * path-blocking cluster holds (console_jam, port_led).
 *
 * The demo build (FW_DEMO = 1, antjam-demo.elf) types `demo` at power-on,
 * for a board on a shelf; Ctrl-C stops it and the console is as ever.
 *
 * The identity builds (FW_IDENT = 1: SCA, 2: Langevin, 3: SCA with the
 * rejection-free engine at f = FW_F) type a fixed script into the same
 * console instead of reading the serial line: the parameters of the host's
 * identity command, FW_MCS MCS (steps) with a stats line every FW_EVERY,
 * then `run`. The console build (FW_IDENT = 4) types the other commands
 * instead: help, help of a parameter, show, status, sets good and bad (a
 * word and a number), an unknown command, a line too long, a short run in
 * csv, then stop and reset. When the script is
 * over they print the peak stack and exit, so an emulator run is a test
 * (tools/ident.sh, tools/size.sh). A
 * console built without the Langevin model (ANTJAM_NO_LANGEVIN, a board.mk's
 * NO_LANGEVIN; no board's now) cannot type that run: there the Langevin identity build runs the model
 * itself, its state where the idle console keeps a run's, and prints the
 * same checksummed lines. */
#include "base/aj_config.h"
#include "console/console.h"
#include "port.h"

#ifndef FW_IDENT
#define FW_IDENT 0
#endif
#ifndef FW_DEMO
#define FW_DEMO 0
#endif
#if FW_IDENT == 2 && defined(ANTJAM_NO_LANGEVIN)
#define FW_DIRECT 1
#include <stddef.h>
#include "reduced/langevin.h"
#else
#define FW_DIRECT 0
#endif

#if FW_DIRECT
/* The model's state where an idle console keeps a run's (con.run), so that
 * this firmware needs no more RAM than the console. */
static union {
    console_t con;
    struct {
        unsigned char idle[offsetof(console_t, run)];
        langevin_t g;
    } direct;
} fw;
#define con fw.con
#else
static console_t con;
#endif

#if FW_IDENT
#define STR_(x) #x
#define STR(x) STR_(x)
#ifndef FW_F
#define FW_F 0
#endif
#if FW_IDENT == 4
#define FW_MODEL ""
#elif FW_IDENT == 1
#define FW_MODEL "sca"
#elif FW_IDENT == 3
#define FW_MODEL "sca\r\nset engine rejection-free"
#else
#define FW_MODEL "langevin\r\nset Gamma 0.245\r\nset dt 1"
#endif
static const char peak[] ANTJAM_ROM = "\n# stack_peak=";
#endif
#if FW_IDENT == 4
static const char script[] ANTJAM_ROM =
    "help\r\nhelp L\r\nshow\r\nstatus\r\nset L 100\r\nset rho 0.1\r\nset Gamma 2.5\r\n"
    "set f 2\r\nset q x\r\nset init x\r\nset nothing 1\r\nbogus\r\nrun now\r\n"
    "set L 10000000000000000000000000000000000000000000000000000000000000000000\r\n"
    "set format csv\r\nset mcs 30\r\nset every 10\r\nrun\r\nshow\r\nstop\r\nreset\r\nshow\r\n";
#elif FW_IDENT && !FW_DIRECT
static const char script[] ANTJAM_ROM =
    "set model " FW_MODEL "\r\nset L 500\r\nset N 75\r\nset f " STR(FW_F) "\r\nset seed 1\r\n"
    "set mcs " STR(FW_MCS) "\r\nset every " STR(FW_EVERY) "\r\nrun\r\n";
#endif
#if FW_IDENT && !FW_DIRECT

static void type_script(void)
{
    const char *s;
    char ch;
    for (s = script; (ch = (char)ANTJAM_ROM_READ_U8(s)) != '\0'; s++) {
        console_feed(&con, (unsigned char)ch);
        while (console_poll(&con))
            port_led(console_jam(&con));
        port_led(console_jam(&con));
    }
}
#elif FW_DIRECT
static void type_script(void)
{
    langevin_t *g = &fw.direct.g;
    const aj_out_t *down = con.down;
    langevin_params_t p;
    langevin_report_t r;
    cksum_t k;
    uint32_t n;
    langevin_params_default(&p); /* L 500, N 75, f 0, Gamma 0.245, dt 1, seed 1 */
    cksum_init(&k, down);
    fmt_char(down, '\n'); /* off the prompt's line */
    langevin_init(g, &p);
    langevin_report_start(&r, g);
    for (n = 0; n < FW_MCS / FW_EVERY; n++) {
        langevin_run(g, FW_EVERY);
        langevin_report_line(&r, g, &k.out);
    }
    langevin_report_summary(g, &k.out);
}
#endif

#if FW_DEMO
static const char demo[] ANTJAM_ROM = "demo\r";
#endif

int main(void)
{
    aj_out_t o = {port_put, 0};
    console_board_t b;
    port_init();
    b.name = port_board();
    b.clock_hz = port_clock_hz();
    b.rx_lost = port_rx_lost;
    console_init(&con, &o, &b); /* b lives as long as main */
#if FW_IDENT
    type_script();
    fmt_str_rom(&o, peak);
    fmt_u64(&o, port_stack_peak());
    fmt_char(&o, '\n');
    return 0;
#else
#if FW_DEMO
    {
        const char *s;
        char ch;
        for (s = demo; (ch = (char)ANTJAM_ROM_READ_U8(s)) != '\0'; s++)
            console_feed(&con, (unsigned char)ch);
    }
#endif
    for (;;) {
        int ch;
        while ((ch = port_getc()) >= 0)
            console_feed(&con, ch);
        console_poll(&con);
        port_led(console_jam(&con));
    }
#endif
}
