/* rtf_cmd.h - subcommands of the rtframe command line.
 *
 * Each subcommand is one file framework/cmd_NAME.c defining one struct rtf_cmd and
 * one line in framework/main.c's table. main() dispatches `rtframe NAME ARGS...` to
 * cmd->main(argc, argv) with argv[0] = NAME; `rtframe NAME --help` prints cmd->help.
 * Exit status: RTF_EXIT_OK, RTF_EXIT_FAIL (a failed run), RTF_EXIT_USAGE (bad input).
 */
#ifndef RTF_CMD_H
#define RTF_CMD_H

#include <stdint.h>
#include <stdio.h>

#include "rtf_error.h"

struct rtf_cmd {
	const char *name;
	const char *summary; /* one line for `rtframe --help` */
	const char *help;    /* full man-page-style text for `rtframe NAME --help` */
	int (*main)(int argc, char **argv);
};

/* Print "rtframe NAME: message" and a hint to stderr; returns RTF_EXIT_USAGE. */
int rtf_cli_usage(const char *cmd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Print diag (or rtf_strerror(code) when diag is empty) to stderr as one line
 * "rtframe: ..."; returns RTF_EXIT_USAGE. */
int rtf_cli_bad_input(const struct rtf_diag *diag, int code);
/* True when argv holds -h or --help before a "--". */
int rtf_cli_wants_help(int argc, char **argv);
/* argv[*i] is NAME: "NAME VALUE" (advances *i past VALUE) or "NAME=VALUE"; returns
 * VALUE. NULL when argv[*i] is another option (a longer name with the same prefix
 * too), or when NAME is last with no VALUE: then *missing = 1 (so the caller can
 * say "option NAME needs a value"). */
const char *rtf_cli_opt_value(int argc, char **argv, int *i, const char *name, int *missing);
/* Strict numbers: the whole of s (decimal), in range, no overflow; 0, or -EINVAL
 * (nothing printed; *out untouched). rtf_cli_parse_ulong refuses a sign;
 * rtf_cli_parse_seed (--seed of run, simulate, compare, sweep) refuses '-' only;
 * rtf_cli_parse_double takes any finite strtod number. */
int rtf_cli_parse_long(const char *s, long lo, long hi, long *out);
int rtf_cli_parse_ulong(const char *s, unsigned long lo, unsigned long hi, unsigned long *out);
int rtf_cli_parse_seed(const char *s, uint64_t *out);
int rtf_cli_parse_double(const char *s, double *out);
/* --prio-range LO-HI (the band the fixed-priority plugins map onto): two strict
 * integers with 1 <= LO <= HI <= 99; 0, or -EINVAL (nothing printed). */
int rtf_cli_parse_prio_range(const char *s, int *lo, int *hi);
/* Load a plugin given with --plugin FILE.so (registers its policies and kinds). */
int rtf_cli_plugin(const char *path, struct rtf_diag *diag);

#endif
