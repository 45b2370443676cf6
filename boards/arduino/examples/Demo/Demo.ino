// Demo: ants walking both ways along two lanes of 64 cells, that jam where
// they meet and clear again, on the serial line at 115200 baud (Tools >
// Serial Monitor), with the LED lit while a jam holds.
//
// At power-on the sketch types `demo` into antjam's console: 25 ants, and a
// line every 16 Monte Carlo sweeps with a character per column, . (empty),
// > and < (ants walking right or left only) and X (both), then t, the flux
// J, the mean cluster size S and n, the ants in the path-blocking cluster
// (the jam). The LED (LED_BUILTIN, pin 13 on the Uno) lights when that
// cluster holds three quarters of the ants and goes dark when it falls
// below a third.
//
// Send `stop` to end it; then the console takes every command of its
// protocol: help, show, set NAME VALUE, run, demo, status, reset.
#include <antjam.h>

static console_t con;
// What the banner calls the board; a string in flash, as the console reads it.
static const char board_name[] ANTJAM_ROM = "arduino";
static const console_board_t board = {board_name, F_CPU, NULL};

// The console's output: a byte to Serial, CR LF at each line end.
static void put(void *ctx, char c)
{
    (void)ctx;
    if (c == '\n')
        Serial.write('\r');
    Serial.write(c);
}
static const aj_out_t out = {put, NULL};

void setup()
{
    Serial.begin(115200);
    pinMode(LED_BUILTIN, OUTPUT);
    console_init(&con, &out, &board); // the banner and the prompt
    for (const char *s = "demo\r"; *s != '\0'; s++)
        console_feed(&con, *s);
}

void loop()
{
    while (Serial.available() > 0)
        console_feed(&con, Serial.read());
    console_poll(&con); // one sweep of the ring, and its line when due
    digitalWrite(LED_BUILTIN, console_jam(&con) ? HIGH : LOW);
}
