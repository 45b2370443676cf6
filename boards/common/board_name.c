/* board_name.c - port_board for every board: its name is the name of its
 * directory under boards/, which firmware.mk passes as BOARD_NAME, so no port
 * spells it again. An ANTJAM_ROM string (port.h): in flash on the uno. */
#include "base/aj_config.h"
#include "port.h"

static const char board_name[] ANTJAM_ROM = BOARD_NAME;

const char *port_board(void)
{
    return board_name;
}
