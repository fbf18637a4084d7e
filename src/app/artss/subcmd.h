/* The subcommands of the artss program (`artss export ...`, and more as they arrive): each is a
 * function that takes the arguments after its name and returns the process exit status. */
#ifndef ARTSS_SUBCMD_H
#define ARTSS_SUBCMD_H

struct subcmd {
    const char *name;
    const char *synopsis;
    int (*run)(int argc, char **argv); /* argv[0] is the subcommand's name */
};

/* The table, ending with a NULL name. */
extern const struct subcmd artss_subcmds[];

int cmd_campaign(int argc, char **argv);
int cmd_export(int argc, char **argv);
int cmd_recover(int argc, char **argv);
int cmd_replay(int argc, char **argv);
int cmd_run(int argc, char **argv);
int cmd_user(int argc, char **argv);

#endif
