// Plotter: the ants' statistics as curves in the Serial Plotter (Tools >
// Serial Plotter, 115200 baud), for two lanes of RING_L cells at density
// RING_RHO: 2 RING_L RING_RHO ants walking both ways.
//
// Every LINE_EVERY Monte Carlo sweeps a line such as
//   Jx1000:93.8 vx100:73.13 S:3.54 n:6.4
// gives the flux J (per 1000 MCS), the mean velocity v (in hundredths),
// the mean cluster size S and n, the ants in the path-blocking cluster, over
// those sweeps: the labels name the curves, and one axis holds them all. A
// jam shows as n climbing towards the number of ants while J and v fall;
// the LED lights while one holds. The run goes on until `stop`.
//
// The console's replies to the commands below are not sent, so that the
// plotter sees nothing but these lines. After `stop` the console answers
// as ever, for instance to `show` or `run`.
#include <antjam.h>

// The run: change them here (RING_L in 2 .. 500, RING_RHO below 1).
#define RING_L "200"
#define RING_RHO "0.1"
#define LINE_EVERY "32"

static console_t con;
static const char board_name[] ANTJAM_ROM = "arduino";
static const console_board_t board = {board_name, F_CPU, NULL};
static const char script[] ANTJAM_ROM =
    "set L " RING_L "\rset rho " RING_RHO "\rset every " LINE_EVERY "\r"
    "set mcs 0\rset format plot\rrun\r";
static bool quiet; // while the script is typed

static void put(void *ctx, char c)
{
    (void)ctx;
    if (quiet)
        return;
    if (c == '\n')
        Serial.write('\r');
    Serial.write(c);
}
static const aj_out_t out = {put, NULL};

void setup()
{
    Serial.begin(115200);
    pinMode(LED_BUILTIN, OUTPUT);
    quiet = true;
    console_init(&con, &out, &board);
    for (const char *s = script; ANTJAM_ROM_READ_U8(s) != '\0'; s++)
        console_feed(&con, ANTJAM_ROM_READ_U8(s));
    quiet = false;
}

void loop()
{
    while (Serial.available() > 0)
        console_feed(&con, Serial.read());
    console_poll(&con);
    digitalWrite(LED_BUILTIN, console_jam(&con) ? HIGH : LOW);
}
