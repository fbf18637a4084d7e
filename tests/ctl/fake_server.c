/* The scripted control-port server used by the client tests (see fake_server.h). */
#include "fake_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

static int listen_local(int *port)
{
    int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0)
        return -1;
    struct sockaddr_in a = {0};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t al = sizeof(a);
    if (bind(fd, (struct sockaddr *)&a, sizeof(a)) < 0 || listen(fd, 4) < 0 ||
        getsockname(fd, (struct sockaddr *)&a, &al) < 0) {
        close(fd);
        return -1;
    }
    *port = ntohs(a.sin_port);
    return fd;
}

static void send_all(int fd, const char *s)
{
    size_t n = strlen(s), done = 0;
    while (done < n) {
        ssize_t w = send(fd, s + done, n - done, MSG_NOSIGNAL);
        if (w <= 0)
            return;
        done += (size_t)w;
    }
}

/* Reads one line byte by byte (slow, but exact: nothing of the next line is consumed). */
static int read_line(int fd, char *buf, size_t len)
{
    size_t n = 0;
    for (;;) {
        char c;
        ssize_t r = recv(fd, &c, 1, 0);
        if (r <= 0)
            return -1;
        if (c == '\n')
            break;
        if (n + 1 < len)
            buf[n++] = c;
    }
    if (n > 0 && buf[n - 1] == '\r')
        n--;
    buf[n] = '\0';
    return 0;
}

static void *serve(void *arg)
{
    struct fake_server *f = arg;
    /* A client that never connects (a test that went wrong) must not hang the test. */
    struct pollfd p = {f->listen_fd, POLLIN, 0};
    if (poll(&p, 1, 5000) != 1)
        return NULL;
    int fd = accept(f->listen_fd, NULL, NULL);
    if (fd < 0)
        return NULL;
    /* A client that never sends must not hang the test for ever. */
    struct timeval tv = {5, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    if (f->greeting != NULL)
        send_all(fd, f->greeting);
    for (int i = 0; i < f->nsteps; i++) {
        const struct fake_step *s = &f->steps[i];
        if (s->expect != NULL) {
            char line[512];
            if (read_line(fd, line, sizeof(line)) < 0)
                break;
            if (f->ngot < FAKE_MAX_GOT)
                snprintf(f->got[f->ngot++], sizeof(f->got[0]), "%s", line);
            if (strcmp(line, s->expect) != 0) {
                f->mismatches++;
                send_all(fd, "error: fake server: not the expected line\n");
                continue;
            }
        }
        if (s->delay_ms > 0) {
            struct timespec ts = {s->delay_ms / 1000, (long)(s->delay_ms % 1000) * 1000000L};
            nanosleep(&ts, NULL);
        }
        send_all(fd, s->send);
        if (s->close_after) {
            close(fd);
            return NULL;
        }
    }
    char c;
    while (recv(fd, &c, 1, 0) > 0) /* until the client closes */
        ;
    close(fd);
    return NULL;
}

int fake_start(struct fake_server *f, const char *greeting, const struct fake_step *steps, int n)
{
    memset(f, 0, sizeof(*f));
    f->greeting = greeting;
    f->steps = steps;
    f->nsteps = n;
    f->listen_fd = listen_local(&f->port);
    if (f->listen_fd < 0)
        return -1;
    if (pthread_create(&f->thread, NULL, serve, f) != 0) {
        close(f->listen_fd);
        return -1;
    }
    return 0;
}

void fake_join(struct fake_server *f)
{
    pthread_join(f->thread, NULL);
    close(f->listen_fd);
}

int fake_closed_port(void)
{
    int port = 0;
    int fd = listen_local(&port);
    if (fd >= 0)
        close(fd);
    return port;
}
