/* csvline.c - one CSV line cut into fields, and a field as a number. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "csvline.h"

bool csvline_split(csvline_t *l)
{
    char *p = l->buf;
    l->buf[strcspn(l->buf, "\r\n")] = '\0';
    l->nf = 0;
    for (;;) {
        if (l->nf == CSVLINE_FIELDS)
            return false;
        l->f[l->nf++] = p;
        p = strchr(p, ',');
        if (!p)
            return true;
        *p++ = '\0';
    }
}

bool csvline_copy(csvline_t *l, const char *text)
{
    size_t n = strcspn(text, "\r\n");
    if (n >= sizeof l->buf)
        return false;
    memcpy(l->buf, text, n);
    l->buf[n] = '\0';
    return csvline_split(l);
}

bool csvline_number(const char *s, double *v)
{
    char *end;
    if (!*s || strchr(" \t", *s))
        return false;
    errno = 0;
    *v = strtod(s, &end);
    return *end == '\0' && errno == 0 && isfinite(*v);
}
