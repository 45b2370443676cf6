/* monitor_out.c - what antjam monitor prints of a record when stdout is no
 * terminal: its fields as text; and what it writes to --csv. */
#include <stdio.h>
#include <string.h>
#include "monitor/monitor.h"

/* "key=value key=value", the form antjam sca prints. */
void monitor_fields_text(const statline_line_t *l, unsigned from, char *out, size_t size)
{
    size_t n = 0;
    unsigned i;
    out[0] = '\0';
    for (i = from; i < l->n && n < size; i++)
        n += (size_t)snprintf(out + n, size - n, "%s%s=%s", i > from ? " " : "", l->key[i],
                              l->val[i]);
}

void monitor_csv_record(monitor_t *m, const statline_line_t *l)
{
    char hdr[STATLINE_MAX_LINE + 1];
    size_t n = 0;
    unsigned i;
    hdr[0] = '\0';
    for (i = 0; i < l->n && n < sizeof hdr; i++)
        n += (size_t)snprintf(hdr + n, sizeof hdr - n, "%s%s", i ? "," : "", l->key[i]);
    if (!m->csv_hdr[0]) {
        memcpy(m->csv_hdr, hdr, sizeof hdr);
        fprintf(m->csv, "%s\n", hdr);
    } else if (strcmp(hdr, m->csv_hdr) != 0) {
        if (!m->csv_warned)
            fprintf(stderr, "antjam monitor: %s: a record with the fields %s, not %s: "
                            "not written\n", m->csv_path, hdr, m->csv_hdr);
        m->csv_warned = 1;
        return;
    }
    for (i = 0; i < l->n; i++)
        fprintf(m->csv, "%s%s", i ? "," : "", l->val[i]);
    fputc('\n', m->csv);
}

