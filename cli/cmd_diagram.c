/* cmd_diagram.c - antjam diagram: the space-time diagram (paper Fig. 5), the
 * state of every column at every K-th MCS, as a matrix gnuplot reads. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include "base/aj_err.h"
#include "cli.h"
#include "cmds.h"
#include "sca/lattice.h"
#include "scaopt.h"

static const cli_flag_t out_flags[] = {
    {"every", "K", "1", "a row every K MCS of the window, at least 1"},
    {"out", "FILE", NULL, "the file to write the matrix to (required; - for stdout)"},
    CLI_FLAGS_END};

static const cli_cmd_t diagram_cmd = {
    "diagram", "--out FILE [flags]",
    "Runs the SCA as antjam sca does (--burn MCS, then a window of --mcs MCS) and\n"
    "writes the space-time diagram: after every --every-th MCS of the window one\n"
    "row with the state of the L columns x = 0 .. L-1, separated by spaces:\n"
    "  0 empty, 1 right-only, 2 left-only, 3 both directions\n"
    "Comment lines (#) first give the parameters. Row r (from 0) is the state at\n"
    "MCS burn + (r + 1) * every since the start.\n",
    CLI_TABLES(scaopt_point_flags, scaopt_flags, out_flags),
    "gnuplot reads the file as a matrix; time horizontal, column vertical:\n"
    "  plot 'FILE' matrix using 2:1:3 with image\n"
    "The same flags and seed give the same bytes.\n"};

int cmd_diagram(int argc, char **argv)
{
    static engine_t e;
    const sca_t *s = engine_sca(&e);
    static char row[2u * ANTJAM_MAX_L + 1u];
    cli_args_t a;
    scaopt_t o;
    uint64_t every, k;
    const char *path;
    FILE *fp;
    aj_out_t out;
    int err = cli_parse(&a, &diagram_cmd, argc, argv), x;
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    if ((err = scaopt_parse(&a, &o)) || (err = scaopt_single_point(&a, &o)))
        return err;
    if ((err = cli_u64(&a, "every", cli_text(&a, "every"), SCAOPT_MCS_MAX, &every)))
        return err;
    if (every == 0)
        return cli_fail(&a, "every", "at least 1 MCS between rows (got '0')");
    if (!cli_given(&a, "out"))
        return cli_fail(&a, "out", "is required: the file to write the diagram to");
    path = cli_text(&a, "out");
    fp = strcmp(path, "-") == 0 ? stdout : fopen(path, "w");
    if (!fp)
        return cli_fail(&a, "out", "%s: %s", path, strerror(errno));

    out.put = cli_put_file;
    out.ctx = fp;
    fmt_str(&out, "# antjam diagram L=");
    fmt_u64(&out, o.p.L);
    fmt_str(&out, " N=");
    fmt_u64(&out, o.p.N);
    fmt_str(&out, " f=");
    fmt_str(&out, cli_text(&a, "f"));
    fmt_str(&out, " seed=");
    fmt_u64(&out, o.p.seed);
    fmt_str(&out, " burn=");
    fmt_u64(&out, o.burn);
    fmt_str(&out, " mcs=");
    fmt_u64(&out, o.mcs);
    fmt_str(&out, " every=");
    fmt_u64(&out, every);
    fmt_str(&out, " engine=");
    fmt_str(&out, engine_name(o.engine));
    fmt_str(&out, "\n# one row per sample, one column state per x: "
                  "0 empty, 1 right-only, 2 left-only, 3 both\n");
    scaopt_start(&e, &o);
    for (k = 1; k <= o.mcs; k++) {
        engine_mcs(&e);
        if (k % every)
            continue;
        for (x = 0; x < (int)o.p.L; x++) {
            row[2 * x] = (char)('0' + lattice_column(&s->lat, x));
            row[2 * x + 1] = ' ';
        }
        row[2 * o.p.L - 1u] = '\n';
        fwrite(row, 1, 2u * o.p.L, fp);
    }
    if (fp != stdout && fclose(fp) != 0) {
        fprintf(stderr, "antjam diagram: %s: %s\n", path, strerror(errno));
        return CLI_EXIT_FAIL;
    }
    return CLI_OK;
}
