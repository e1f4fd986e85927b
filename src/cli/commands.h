/* commands.h: the wcfit subcommands.  Each takes the command's own argv
 * (argv[0] is the command name), writes its report and returns a status:
 * WC_OK, WC_EFAIL (numerical failure) or WC_EINPUT (usage or input error),
 * with the message in wc_error_message(). */
#ifndef WC_COMMANDS_H
#define WC_COMMANDS_H

int wc_cmd_modes(int argc, char **argv);
int wc_cmd_frf(int argc, char **argv);
int wc_cmd_peaks(int argc, char **argv);
int wc_cmd_fit(int argc, char **argv);
int wc_cmd_sweep(int argc, char **argv);
int wc_cmd_merge(int argc, char **argv);
int wc_cmd_weighting(int argc, char **argv);
int wc_cmd_seat(int argc, char **argv);
int wc_cmd_transient(int argc, char **argv);

/* Usage text of a command (any of the above by name: "modes", "frf",
 * "peaks", "fit", "sweep", "merge", "weighting", "seat", "transient") or of
 * wcfit (NULL). */
const char *wc_cmd_usage(const char *cmd);

#endif
