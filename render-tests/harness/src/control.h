/* --control (with --window): the live preview's protocol. The caller (the
 * Java side's HarnessWindow) writes commands on stdin, one a line; the
 * harness reads them between frames without blocking, and prints
 * acknowledgements and input events on stdout. The lines are described once,
 * in HarnessInterface.Control, and generated into harness_interface.h. */
#ifndef WEAVER_CONTROL_H
#define WEAVER_CONTROL_H

#include <stddef.h>

#include "harness_interface.h" /* CONTROL_* */

struct App;

typedef struct {
    char line[CONTROL_LINE_MAX]; /* the command being read */
    size_t line_len;
    char *args_text;                  /* the loaded arguments file; opt's paths point into it */
    char *args[CONTROL_ARGS_MAX + 2]; /* argv for the option parser: a name, the arguments, NULL */
    char loaded[CONTROL_LINE_MAX];    /* to acknowledge once presented; "" when nothing is */
    char capture[CONTROL_LINE_MAX];   /* the file the next presented picture goes to; "" when none */
    int reloaded;                     /* inputs were replaced: the window's commands must be recorded again */
    int redraw;                       /* something changed: draw and present */
    int quit;
} Control;

/* Reads every complete command waiting on stdin and carries it out; returns
 * at once when none is waiting. The end of stdin is quit. */
void control_poll(struct App *app);

/* Reads the arguments file of a load command into c->args; 0 on success,
 * otherwise a reason in err. */
int control_read_args(Control *c, const char *path, int *argc, char *err, size_t err_len);

void control_free(Control *c);

#endif
