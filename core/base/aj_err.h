/* aj_err.h - antjam's error codes: negative values, 0 is success.
 *
 * Every core function that can refuse its input returns one of these and then
 * has changed nothing. aj_strerror gives a short fixed message for each.
 */
#ifndef AJ_ERR_H
#define AJ_ERR_H

typedef enum {
    AJ_OK = 0,
    AJ_ERR_L = -1,        /* L outside 2 .. ANTJAM_MAX_L */
    AJ_ERR_N = -2,        /* N outside 1 .. 2L-1 */
    AJ_ERR_PROB = -3,     /* a probability outside [0, 1] */
    AJ_ERR_INIT = -4,     /* unknown initial condition */
    AJ_ERR_PBC_N = -5,    /* pbc initial condition needs N even */
    AJ_ERR_PBC_L = -6,    /* pbc initial condition needs L = (N + 20) / 2 */
    AJ_ERR_SYNTAX = -7,   /* a number that does not parse */
    AJ_ERR_RANGE = -8,    /* a number that parses but is out of range */
    AJ_ERR_ARG = -9,      /* an argument that is not allowed here */
    AJ_ERR_NOT_INT = -10, /* a number that must be whole and is not */
    AJ_ERR_RED_L = -11,   /* reduced model: L outside 1 .. REDUCED_L_MAX */
    AJ_ERR_RED_N = -12,   /* reduced model: N outside [1, 2L) */
    AJ_ERR_GAMMA = -13,   /* Gamma outside [0.001, 1000] */
    AJ_ERR_DT = -14       /* dt outside (0, 100] */
} aj_err_t;

/* A short message for an error code ("" when built with ANTJAM_NO_ERRSTR).
 * It lives in ANTJAM_ROM (aj_config.h): on AVR read it with ANTJAM_ROM_READ_U8 or
 * print it with fmt_str_rom; elsewhere it is an ordinary string. */
const char *aj_strerror(int err);

#endif
