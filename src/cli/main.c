/* main.c: the wcfit command: dispatch to a subcommand (commands.h's table),
 * install the signal handlers, and report errors as
 * "wcfit: message" with the status as exit code (0 ok, 1 numerical failure,
 * 2 usage or input error). */
#include <gsl/gsl_errno.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "error.h"
#include "file.h"
#include "progress.h"

/* Ctrl-C, scancel, parallel --halt: the command says where it was, the
 * output being written leaves no temporary file behind, and the process
 * dies of the signal as it would have. */
static void on_signal(int sig)
{
    wc_progress_interrupted();
    wc_output_abandon();
    signal(sig, SIG_DFL);
    raise(sig);
}

int main(int argc, char **argv)
{
    int status;
    const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaction(sigs[i], &sa, NULL);
    /* a file-size limit (ulimit -f) fails the write (EFBIG) instead of
       killing the process mid-file: the output's error path reports it and
       removes its temporary file */
    signal(SIGXFSZ, SIG_IGN);
    wc_init();
    if (argc < 2) {
        fputs(wc_usage_main, stderr);
        return WC_EINPUT;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        fputs(wc_usage_main, stdout);
        return WC_OK;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("wcfit %s\n", wc_version());
        return WC_OK;
    }
    const wc_command_t *cmd = wc_command_lookup(argv[1]);
    int skip = 1; /* the command's argv starts at its name */
    if (!cmd && argv[1][0] != '-' && strchr(argv[1], '.')) {
        /* "wcfit MODEL DATA ...": the main job, a fit */
        cmd = wc_command_lookup("fit");
        argv[0] = (char *) "fit";
        skip = 0;
    }
    if (cmd) {
        status = wc_command_run(cmd, argc - skip, argv + skip);
        if (status)
            fprintf(stderr, "wcfit: %s\n", wc_error_message());
        wc_file_forget();
        return status;
    }
    const char *names[64];
    char known[512] = "", hint[160];
    size_t nc = 0;
    for (const wc_command_t *c = wc_commands; c->name && nc < 64; c++) {
        names[nc++] = c->name;
        snprintf(known + strlen(known), sizeof known - strlen(known), "%s%s",
                 nc > 1 ? (c[1].name ? ", " : " or ") : "", c->name);
    }
    wc_did_you_mean(argv[1], names, nc, hint, sizeof hint);
    fprintf(stderr, "wcfit: unknown command '%s'%s (expected %s; see wcfit --help)\n",
            argv[1], hint, known);
    return WC_EINPUT;
}
