#include "control.h"

#include "app.h"

#include <errno.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The whole file into a NUL-terminated buffer, at most CONTROL_ARGS_FILE_MAX bytes. */
static char *read_text(const char *path, char *err, size_t err_len)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, err_len, "%s: cannot read: %s", path, strerror(errno));
        return NULL;
    }
    char *text = malloc(CONTROL_ARGS_FILE_MAX + 1);
    size_t n = text ? fread(text, 1, CONTROL_ARGS_FILE_MAX + 1, f) : 0;
    int bad = !text || ferror(f) || n > CONTROL_ARGS_FILE_MAX;
    fclose(f);
    if (bad) {
        snprintf(err, err_len, "%s: unreadable or over %d bytes", path, CONTROL_ARGS_FILE_MAX);
        free(text);
        return NULL;
    }
    text[n] = 0;
    return text;
}

int control_read_args(Control *c, const char *path, int *argc, char *err, size_t err_len)
{
    char *text = read_text(path, err, err_len);
    if (!text)
        return -1;
    int n = 0;
    c->args[n++] = "weaver-render";
    for (char *line = text; *line;) {
        char *end = strchr(line, '\n');
        if (end)
            *end = 0;
        if (n > CONTROL_ARGS_MAX) {
            snprintf(err, err_len, "%s: more than %d arguments", path, CONTROL_ARGS_MAX);
            free(text);
            return -1;
        }
        if (*line)
            c->args[n++] = line;
        line = end ? end + 1 : line + strlen(line);
    }
    c->args[n] = NULL;
    free(c->args_text); /* the old options are no longer read once these are parsed */
    c->args_text = text;
    *argc = n;
    return 0;
}

static void copy_argument(App *app, char *dst, const char *line, const char *prefix)
{
    const char *arg = line + strlen(prefix);
    if (!*arg)
        app_fail(app, EXIT_USAGE, "--control: \"%s\" needs a file", line);
    snprintf(dst, CONTROL_LINE_MAX, "%s", arg);
}

static void run_command(App *app, const char *line)
{
    Control *c = &app->control;
    if (strncmp(line, CONTROL_LOAD, strlen(CONTROL_LOAD)) == 0) {
        char path[CONTROL_LINE_MAX];
        copy_argument(app, path, line, CONTROL_LOAD);
        app_reload(app, path);
        snprintf(c->loaded, sizeof c->loaded, "%s", path);
        c->reloaded = c->redraw = 1;
    } else if (strncmp(line, CONTROL_CAPTURE, strlen(CONTROL_CAPTURE)) == 0) {
        copy_argument(app, c->capture, line, CONTROL_CAPTURE);
        c->redraw = 1;
    } else if (strcmp(line, CONTROL_QUIT) == 0) {
        c->quit = 1;
    } else {
        app_fail(app, EXIT_USAGE, "--control: unknown command \"%.80s\"", line);
    }
}

/* Splits what was read into lines and runs each complete one. */
static void take_bytes(App *app, const char *bytes, size_t n)
{
    Control *c = &app->control;
    for (size_t i = 0; i < n && !c->quit; i++) {
        if (bytes[i] != '\n') {
            if (c->line_len + 1 >= sizeof c->line)
                app_fail(app, EXIT_USAGE, "--control: a command longer than %d bytes", CONTROL_LINE_MAX - 1);
            c->line[c->line_len++] = bytes[i];
            continue;
        }
        c->line[c->line_len] = 0;
        c->line_len = 0;
        run_command(app, c->line);
    }
}

void control_poll(App *app)
{
    Control *c = &app->control;
    struct pollfd in = {.fd = STDIN_FILENO, .events = POLLIN};
    while (!c->quit && poll(&in, 1, 0) > 0) {
        char bytes[CONTROL_LINE_MAX];
        ssize_t n = read(STDIN_FILENO, bytes, sizeof bytes);
        if (n < 0 && (errno == EINTR || errno == EAGAIN))
            continue;
        if (n <= 0) {
            c->quit = 1; /* the caller is gone */
            break;
        }
        take_bytes(app, bytes, (size_t)n);
    }
}

void control_free(Control *c)
{
    free(c->args_text);
    c->args_text = NULL;
}
