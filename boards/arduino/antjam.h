/* antjam.h - the antjam library for the Arduino IDE (`make arduino`): the
 * serial console of docs/protocol.md, with the SCA and, where the flash
 * holds it, the Langevin model behind it. A sketch includes this header
 * alone; src/ holds core/'s folders as they are, and the options come from
 * the board the IDE compiles for (base/aj_target.h), with no flags.
 *
 * A sketch owns a console_t and drives it as every board's firmware does
 * (console/console.h): each byte Serial receives to console_feed, then one
 * console_poll per loop(); what the console prints goes out through an
 * aj_out_t whose put writes a byte to Serial ("\n" ends a line; a CR before
 * it suits every terminal). The examples (File > Examples > antjam) show it.
 */
#ifndef ANTJAM_H
#define ANTJAM_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif
#include "console/console.h"
#ifdef __cplusplus
}
#endif

#endif
