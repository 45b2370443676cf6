/* aj_err.c - messages for antjam's error codes. */
#include "aj_config.h"
#include "aj_err.h"

const char *aj_strerror(int err)
{
#ifdef ANTJAM_NO_ERRSTR
    (void)err;
    return "";
#else
    switch (err) {
    case AJ_OK: return "ok";
    case AJ_ERR_L: return "L must be in 2 .. ANTJAM_MAX_L";
    case AJ_ERR_N: return "N must be in 1 .. 2L-1";
    case AJ_ERR_PROB: return "a probability must be in [0, 1]";
    case AJ_ERR_INIT: return "init must be random or pbc";
    case AJ_ERR_PBC_N: return "init pbc needs an even N";
    case AJ_ERR_PBC_L: return "init pbc needs L = (N + 20) / 2";
    case AJ_ERR_SYNTAX: return "not a number";
    case AJ_ERR_RANGE: return "number out of range";
    case AJ_ERR_ARG: return "argument not allowed";
    case AJ_ERR_NOT_INT: return "not a whole number";
    case AJ_ERR_RED_L: return "L must be in 1 .. 32767";
    case AJ_ERR_RED_N: return "N must be at least 1 and below 2L";
    case AJ_ERR_GAMMA: return "Gamma must be in [0.001, 1000]";
    case AJ_ERR_DT: return "dt must be above 0 and at most 100";
    default: return "unknown error";
    }
#endif
}
