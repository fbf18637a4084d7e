/* `artss user add|remove|passwd NAME`: manages the web console's users file. Passwords are read
 * from the terminal without echo (twice), or one line from standard input with --password-stdin
 * for scripts. */
#include <getopt.h>
#include <sodium.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

#include "console/con_users.h"
#include "subcmd.h"

static void user_usage(FILE *f)
{
    fprintf(f,
            "usage: artss user add NAME [--role instructor|operator] [--file FILE] "
            "[--password-stdin]\n"
            "       artss user passwd NAME [--file FILE] [--password-stdin]\n"
            "       artss user remove NAME [--file FILE]\n"
            "Manages the web console's users (default file: %s, or $ARTSS_USERS).\n"
            "Roles: instructor (everything) and operator (telecommands and displays; the\n"
            "default). Passwords: %d to %d characters.\n"
            "  --role ROLE       the new user's role: instructor or operator (default operator)\n"
            "  --file FILE       the users file\n"
            "  --password-stdin  read the password as one line from standard input, without\n"
            "                    asking twice (for scripts)\n"
            "  -h, --help        print this help and exit\n",
            CON_USERS_DEFAULT, CON_PASS_MIN, CON_PASS_MAX);
}

static int read_line(FILE *in, const char *prompt, char *buf, size_t len)
{
    if (prompt != NULL) {
        fputs(prompt, stderr);
        fflush(stderr);
    }
    if (fgets(buf, (int)len, in) == NULL)
        return -1;
    buf[strcspn(buf, "\r\n")] = '\0';
    if (prompt != NULL)
        fputc('\n', stderr);
    return 0;
}

/* The password, from the terminal without echo (asked twice) or from stdin. */
static int get_password(bool from_stdin, char *buf, size_t len)
{
    if (from_stdin)
        return read_line(stdin, NULL, buf, len);
    FILE *tty = fopen("/dev/tty", "r");
    if (tty == NULL) {
        fprintf(stderr, "artss user: no terminal to ask for the password; use --password-stdin\n");
        return -1;
    }
    struct termios old, quiet;
    int fd = fileno(tty);
    bool ok = tcgetattr(fd, &old) == 0;
    quiet = old;
    quiet.c_lflag &= ~(tcflag_t)ECHO;
    if (ok)
        tcsetattr(fd, TCSAFLUSH, &quiet);
    char again[CON_PASS_MAX + 2];
    int rc = read_line(tty, "password: ", buf, len);
    if (rc == 0)
        rc = read_line(tty, "again: ", again, sizeof(again));
    if (ok)
        tcsetattr(fd, TCSAFLUSH, &old);
    fclose(tty);
    if (rc == 0 && strcmp(buf, again) != 0) {
        fprintf(stderr, "artss user: the two passwords differ\n");
        rc = -1;
    }
    sodium_memzero(again, sizeof(again));
    return rc;
}

int cmd_user(int argc, char **argv)
{
    static const struct option longs[] = {
        {"role", required_argument, NULL, 'r'},
        {"file", required_argument, NULL, 'f'},
        {"password-stdin", no_argument, NULL, 's'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    const char *file = getenv("ARTSS_USERS") != NULL ? getenv("ARTSS_USERS") : CON_USERS_DEFAULT;
    const char *role_s = "operator";
    bool from_stdin = false;
    int ch;
    while ((ch = getopt_long(argc, argv, "h", longs, NULL)) != -1) {
        switch (ch) {
        case 'r':
            role_s = optarg;
            break;
        case 'f':
            file = optarg;
            break;
        case 's':
            from_stdin = true;
            break;
        case 'h':
            user_usage(stdout);
            return 0;
        default: /* getopt has said what was wrong */
            fprintf(stderr, "artss user: see artss user --help\n");
            return 2;
        }
    }
    if (argc - optind != 2) {
        fprintf(stderr, "artss user: expected an operation and a NAME (see artss user --help)\n");
        return 2;
    }
    const char *op = argv[optind], *name = argv[optind + 1];
    char err[400];
    enum con_role role;
    if (con_role_parse(role_s, &role) != 0) {
        fprintf(stderr, "artss user: --role: expected instructor or operator, got '%s'\n", role_s);
        return 2;
    }
    if (con_users_init(err, sizeof(err)) != 0 || con_users_name_ok(name, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss user: %s\n", err);
        return 2;
    }
    char pass[CON_PASS_MAX + 2];
    int rc;
    if (strcmp(op, "add") == 0 || strcmp(op, "passwd") == 0) {
        if (get_password(from_stdin, pass, sizeof(pass)) != 0) {
            fprintf(stderr, "artss user: no password given\n");
            return 2;
        }
        rc = op[0] == 'a' ? con_users_add(file, name, role, pass, err, sizeof(err))
                          : con_users_passwd(file, name, pass, err, sizeof(err));
        sodium_memzero(pass, sizeof(pass));
    } else if (strcmp(op, "remove") == 0) {
        rc = con_users_remove(file, name, err, sizeof(err));
    } else {
        fprintf(stderr, "artss user: unknown operation '%s' (add, passwd or remove)\n", op);
        return 2;
    }
    if (rc != 0) {
        fprintf(stderr, "artss user: %s\n", err);
        return 1;
    }
    printf("artss user: %s %s%s%s in %s\n",
           op[0] == 'a'   ? "added"
           : op[0] == 'p' ? "changed the password of"
                          : "removed",
           name, op[0] == 'a' ? " as " : "", op[0] == 'a' ? role_s : "", file);
    return 0;
}
