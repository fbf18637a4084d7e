/* libFuzzer target: the YAML configuration loader (config/cfg.c, yamlload.c, the models' schemas
 * and parameter checks). Input byte 0, bit 0 clear: the rest is a scenario of the shipped
 * spacecraft; set: the rest is a spacecraft.yaml, loaded with a fixed scenario. A configuration
 * either loads or is refused with a reason naming the file. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config/cfg.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A data directory of our own: the shipped spacecraft by a link, and one to fuzz. */
static const char *data_dir(void)
{
    static char dir[64];
    if (dir[0] != '\0')
        return dir;
    char p[1400];
    const char *data = getenv("ARTSS_DATA_DIR");
    snprintf(dir, sizeof(dir), "/tmp/artss-fuzzcfg-XXXXXX");
    if (mkdtemp(dir) == NULL)
        abort();
    snprintf(p, sizeof(p), "%s/spacecraft", dir);
    mkdir(p, 0700);
    snprintf(p, sizeof(p), "%s/scenarios", dir);
    mkdir(p, 0700);
    snprintf(p, sizeof(p), "%s/spacecraft/artss-geo", dir);
    char target[1200];
    snprintf(target, sizeof(target), "%s/spacecraft/artss-geo",
             data != NULL ? data : ARTSS_DATA_DIR);
    if (symlink(target, p) != 0)
        abort();
    snprintf(p, sizeof(p), "%s/spacecraft/fz", dir);
    mkdir(p, 0700);
    snprintf(p, sizeof(p), "%s/scenarios/fixed.yaml", dir);
    FILE *f = fopen(p, "w");
    if (f == NULL)
        abort();
    fputs("name: fixed\nspacecraft: fz\nepoch: 2027-03-15T00:00:00Z\n", f);
    fclose(f);
    return dir;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    const char *dir = data_dir();
    bool sc = (data[0] & 1u) != 0;
    char p[200];
    snprintf(p, sizeof(p), sc ? "%s/spacecraft/fz/spacecraft.yaml" : "%s/scenarios/fz.yaml", dir);
    FILE *f = fopen(p, "wb");
    if (f == NULL)
        abort();
    fwrite(data + 1, 1, size - 1, f);
    fclose(f);
    struct cfg c;
    char err[1200] = "";
    if (cfg_load(&c, dir, sc ? "fixed" : "fz", err, sizeof(err)) == 0)
        cfg_free(&c);
    else if (strstr(err, ".yaml") == NULL)
        abort(); /* a refusal names the file */
    return 0;
}
