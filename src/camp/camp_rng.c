/* The campaign's random numbers. Every sample is a pure function of (campaign seed, run id,
 * dispersion index): splitmix64 (Steele, Lea and Flood 2014) mixes the three into the state of a
 * xoshiro256** generator (Blackman and Vigna 2018), so no sample depends on which worker ran
 * what, or in which order. */
#include <math.h>

#include "camp/camp.h"

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

uint64_t camp_fnv1a(const char *s)
{
    uint64_t h = 0xcbf29ce484222325ULL;
    for (; *s != '\0'; s++) {
        h ^= (unsigned char)*s;
        h *= 0x100000001b3ULL;
    }
    return h;
}

void camp_rng_seed(struct camp_rng *r, uint64_t seed, uint64_t id_hash, uint64_t stream)
{
    uint64_t x = seed;
    x = splitmix64(&x) ^ id_hash;
    x = splitmix64(&x) ^ stream;
    for (int i = 0; i < 4; i++)
        r->s[i] = splitmix64(&x);
}

uint64_t camp_rng_next(struct camp_rng *r)
{
    uint64_t *s = r->s;
    uint64_t out = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return out;
}

double camp_rng_uniform(struct camp_rng *r)
{
    return (double)(camp_rng_next(r) >> 11) * 0x1.0p-53;
}

double camp_rng_normal(struct camp_rng *r)
{
    /* Box-Muller with u1 in (0, 1] so the logarithm is finite; one of the pair is used, so a
     * sample never depends on an earlier call. */
    double u1 = 1.0 - camp_rng_uniform(r), u2 = camp_rng_uniform(r);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}
