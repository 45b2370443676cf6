/* aj_err.c - messages for antjam's error codes, kept in ANTJAM_ROM (flash on AVR,
 * where the RAM could not spare them). */
#include "base/aj_config.h"
#include "base/aj_err.h"

#ifdef ANTJAM_NO_ERRSTR
static const char m_none[] ANTJAM_ROM = "";

const char *aj_strerror(int err)
{
    (void)err;
    return m_none;
}
#else
static const char m_ok[] ANTJAM_ROM = "ok";
static const char m_L[] ANTJAM_ROM = "L must be in 2 .. ANTJAM_MAX_L";
static const char m_N[] ANTJAM_ROM = "N must be in 1 .. 2L-1";
static const char m_prob[] ANTJAM_ROM = "a probability must be in [0, 1]";
static const char m_init[] ANTJAM_ROM = "init must be random or pbc";
static const char m_pbc_n[] ANTJAM_ROM = "init pbc needs an even N";
static const char m_pbc_l[] ANTJAM_ROM = "init pbc needs L = (N + 20) / 2";
static const char m_syntax[] ANTJAM_ROM = "not a number";
static const char m_range[] ANTJAM_ROM = "number out of range";
static const char m_arg[] ANTJAM_ROM = "argument not allowed";
static const char m_not_int[] ANTJAM_ROM = "not a whole number";
static const char m_red_l[] ANTJAM_ROM = "L must be in 1 .. 32767";
static const char m_red_n[] ANTJAM_ROM = "N must be at least 1 and below 2L";
static const char m_gamma[] ANTJAM_ROM = "Gamma must be in [0.001, 1000]";
static const char m_dt[] ANTJAM_ROM = "dt must be above 0 and at most 100";
static const char m_unknown[] ANTJAM_ROM = "unknown error";

const char *aj_strerror(int err)
{
    switch (err) {
    case AJ_OK: return m_ok;
    case AJ_ERR_L: return m_L;
    case AJ_ERR_N: return m_N;
    case AJ_ERR_PROB: return m_prob;
    case AJ_ERR_INIT: return m_init;
    case AJ_ERR_PBC_N: return m_pbc_n;
    case AJ_ERR_PBC_L: return m_pbc_l;
    case AJ_ERR_SYNTAX: return m_syntax;
    case AJ_ERR_RANGE: return m_range;
    case AJ_ERR_ARG: return m_arg;
    case AJ_ERR_NOT_INT: return m_not_int;
    case AJ_ERR_RED_L: return m_red_l;
    case AJ_ERR_RED_N: return m_red_n;
    case AJ_ERR_GAMMA: return m_gamma;
    case AJ_ERR_DT: return m_dt;
    default: return m_unknown;
    }
}
#endif
