/* yamlpos: walks libyaml's event stream along a key path and returns the line of the node found. */
#include "config/yamlpos.h"

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

/* One step of a key path: a mapping key, or a sequence index when key is empty. */
struct step {
    char key[96];
    long index;
};

static int split_path(const char *path, struct step *steps, int max)
{
    int n = 0;
    const char *p = path;
    while (*p != '\0' && n < max) {
        if (*p == '.') {
            p++;
            continue;
        }
        struct step *s = &steps[n++];
        s->key[0] = '\0';
        s->index = -1;
        if (*p == '[') {
            s->index = strtol(p + 1, (char **)&p, 10);
            if (*p == ']')
                p++;
            continue;
        }
        size_t k = 0;
        while (*p != '\0' && *p != '.' && *p != '[' && k + 1 < sizeof(s->key))
            s->key[k++] = *p++;
        s->key[k] = '\0';
    }
    return n;
}

/* Skips the node whose first event is ev (already consumed), so the parser is after its end. */
static int skip_node(yaml_parser_t *ps, const yaml_event_t *ev)
{
    if (ev->type != YAML_MAPPING_START_EVENT && ev->type != YAML_SEQUENCE_START_EVENT)
        return 0;
    int depth = 1;
    while (depth > 0) {
        yaml_event_t e;
        if (!yaml_parser_parse(ps, &e))
            return -1;
        if (e.type == YAML_MAPPING_START_EVENT || e.type == YAML_SEQUENCE_START_EVENT)
            depth++;
        else if (e.type == YAML_MAPPING_END_EVENT || e.type == YAML_SEQUENCE_END_EVENT)
            depth--;
        else if (e.type == YAML_STREAM_END_EVENT)
            depth = 0;
        yaml_event_delete(&e);
    }
    return 0;
}

/* With the parser just past the start of a collection (ev), descends into the child the step
 * names. Returns the line of that child's first event, leaving the parser after it; 0 if absent. */
static int find_child(yaml_parser_t *ps, const yaml_event_t *coll, const struct step *st,
                      yaml_event_t *child)
{
    long i = 0;
    for (;;) {
        yaml_event_t e;
        if (!yaml_parser_parse(ps, &e))
            return 0;
        if (e.type == YAML_MAPPING_END_EVENT || e.type == YAML_SEQUENCE_END_EVENT ||
            e.type == YAML_STREAM_END_EVENT) {
            yaml_event_delete(&e);
            return 0;
        }
        if (coll->type == YAML_SEQUENCE_START_EVENT) {
            if (i++ == st->index) {
                *child = e;
                return (int)e.start_mark.line + 1;
            }
            skip_node(ps, &e);
            yaml_event_delete(&e);
            continue;
        }
        /* Mapping: e is a key, then comes its value. */
        bool match =
            e.type == YAML_SCALAR_EVENT && strcmp((const char *)e.data.scalar.value, st->key) == 0;
        int key_line = (int)e.start_mark.line + 1;
        skip_node(ps, &e);
        yaml_event_delete(&e);
        yaml_event_t v;
        if (!yaml_parser_parse(ps, &v))
            return 0;
        if (match) {
            *child = v;
            return key_line;
        }
        skip_node(ps, &v);
        yaml_event_delete(&v);
    }
}

/* Walks PS to the node at KEYPATH; on success *node is that node's first event (to delete) and
 * the return is its line (for a mapping value: its key's line), else 0. */
static int walk(yaml_parser_t *ps, const char *keypath, yaml_event_t *node)
{
    struct step steps[16];
    int n = split_path(keypath, steps, 16);
    yaml_event_t cur;
    /* Move to the document's root node. */
    for (;;) {
        if (!yaml_parser_parse(ps, &cur))
            return 0;
        if (cur.type == YAML_MAPPING_START_EVENT || cur.type == YAML_SEQUENCE_START_EVENT ||
            cur.type == YAML_SCALAR_EVENT)
            break;
        if (cur.type == YAML_STREAM_END_EVENT) {
            yaml_event_delete(&cur);
            return 0;
        }
        yaml_event_delete(&cur);
    }
    int line = (int)cur.start_mark.line + 1;
    for (int i = 0; i < n && line > 0; i++) {
        yaml_event_t child;
        bool collection =
            cur.type == YAML_MAPPING_START_EVENT || cur.type == YAML_SEQUENCE_START_EVENT;
        line = collection ? find_child(ps, &cur, &steps[i], &child) : 0;
        yaml_event_delete(&cur);
        if (line == 0)
            return 0;
        cur = child;
    }
    *node = cur;
    return line;
}

int yamlpos_line(const char *path, const char *keypath)
{
    FILE *f = fopen(path, "r");
    if (f == NULL)
        return 0;
    yaml_parser_t ps;
    yaml_parser_initialize(&ps);
    yaml_parser_set_input_file(&ps, f);
    yaml_event_t node;
    int line = walk(&ps, keypath, &node);
    if (line > 0)
        yaml_event_delete(&node);
    yaml_parser_delete(&ps);
    fclose(f);
    return line;
}

int yamlpos_scalar_span(const char *buf, size_t len, const char *keypath, size_t *start,
                        size_t *end)
{
    yaml_parser_t ps;
    yaml_parser_initialize(&ps);
    yaml_parser_set_input_string(&ps, (const unsigned char *)buf, len);
    yaml_event_t node;
    int line = walk(&ps, keypath, &node);
    int rc = -1;
    if (line > 0) {
        if (node.type == YAML_SCALAR_EVENT) {
            *start = node.start_mark.index;
            *end = node.end_mark.index;
            rc = line;
        } else {
            rc = 0; /* there, but a mapping or a sequence */
        }
        yaml_event_delete(&node);
    }
    yaml_parser_delete(&ps);
    return rc;
}
