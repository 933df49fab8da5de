/* Shared plumbing for softgl's bench workloads.
 *
 * Each workload is one C file that includes this header, defines
 * `setup(w, h)` (build its per-run data, untimed) and `frame(i, w, h)`
 * (draw frame i with GL 1.x immediate mode), and calls bench_main() from
 * main(). bench_main() parses `width height frames`, creates an OSMesa
 * context (RGBA, 24-bit depth, 8-bit stencil) on a GL_UNSIGNED_BYTE buffer,
 * renders one untimed warm-up frame, then times `frames` frames, each ending
 * in glFinish(), with clock_gettime(CLOCK_MONOTONIC), and prints
 *
 *     fps <value> frames <n> seconds <s> nonbg <fraction>
 *
 * `nonbg` is the fraction of pixels of the last frame that differ from the
 * clear colour, a cheap check that the library really drew something
 * (the runner compares it between libraries).
 *
 * A workload whose size is a count of things (triangles) may define
 * BENCH_COUNT_DEFAULT before including this header: it then also accepts
 * `width height frames count` and reads the count from `bench_count`
 * (BENCH_COUNT_DEFAULT when the argument is absent, so the three-argument
 * run is unchanged). The scaling bench sweeps it (10k .. 1M triangles).
 *
 * Exit status: 0 on success, 2 on bad arguments, 3 when the context cannot
 * be created or made current.
 */
#ifndef SOFTGL_BENCH_H
#define SOFTGL_BENCH_H

#define _POSIX_C_SOURCE 199309L
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

/* Clear colour of every workload (0.05, 0.05, 0.1) as bytes, for nonbg. */
#define BENCH_CLEAR_R 0.05f
#define BENCH_CLEAR_G 0.05f
#define BENCH_CLEAR_B 0.10f

static void setup(int w, int h);
static void frame(int i, int w, int h);

#ifdef BENCH_COUNT_DEFAULT
/* The largest count accepted: keeps count * (bytes per item) far from
 * overflowing size_t and the run within memory. */
#define BENCH_COUNT_MAX 10000000
static int bench_count = BENCH_COUNT_DEFAULT;
#endif

/* Deterministic xorshift32: the same sequence on every run and library. */
static uint32_t bench_rng_state = 2463534242u;
static inline uint32_t bench_rand(void)
{
    uint32_t x = bench_rng_state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    bench_rng_state = x;
    return x;
}
/* Uniform in [0, 1). */
static inline float bench_frand(void) { return (float)(bench_rand() >> 8) * (1.0f / 16777216.0f); }
/* Uniform in [lo, hi). */
static inline float bench_frange(float lo, float hi) { return lo + (hi - lo) * bench_frand(); }

static inline void *bench_alloc(size_t n)
{
    void *p = malloc(n);
    if (!p) {
        fprintf(stderr, "out of memory (%zu bytes)\n", n);
        exit(3);
    }
    return p;
}

/* Projection in window pixels: x right, y up; glOrtho's z in [-1, 1], where
 * z = +1 is nearest to the viewer and z = -1 farthest. */
static inline void bench_pixel_projection(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static inline double bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static inline int bench_byte_close(unsigned char a, float f)
{
    int b = (int)(f * 255.0f + 0.5f);
    int d = (int)a - b;
    return d >= -2 && d <= 2;
}

static inline double bench_nonbg(const unsigned char *buf, int w, int h)
{
    long n = (long)w * h, diff = 0;
    for (long i = 0; i < n; i++) {
        const unsigned char *p = buf + 4 * i;
        if (!(bench_byte_close(p[0], BENCH_CLEAR_R) && bench_byte_close(p[1], BENCH_CLEAR_G) &&
              bench_byte_close(p[2], BENCH_CLEAR_B)))
            diff++;
    }
    return n ? (double)diff / (double)n : 0.0;
}

static inline int bench_main(int argc, char **argv)
{
#ifdef BENCH_COUNT_DEFAULT
    if (argc != 4 && argc != 5) {
        fprintf(stderr, "usage: %s width height frames [count]\n", argv[0]);
        return 2;
    }
    if (argc == 5) {
        bench_count = atoi(argv[4]);
        if (bench_count <= 0 || bench_count > BENCH_COUNT_MAX) {
            fprintf(stderr, "bad arguments: count must be in 1..%d\n", BENCH_COUNT_MAX);
            return 2;
        }
    }
#else
    if (argc != 4) {
        fprintf(stderr, "usage: %s width height frames\n", argv[0]);
        return 2;
    }
#endif
    int w = atoi(argv[1]), h = atoi(argv[2]), frames = atoi(argv[3]);
    if (w <= 0 || h <= 0 || frames <= 0 || w > 16384 || h > 16384) {
        fprintf(stderr, "bad arguments: width height frames must be positive\n");
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 3;
    }
    unsigned char *buf = bench_alloc((size_t)w * (size_t)h * 4);
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        OSMesaDestroyContext(ctx);
        free(buf);
        return 3;
    }
    glClearColor(BENCH_CLEAR_R, BENCH_CLEAR_G, BENCH_CLEAR_B, 1.0f);
    glClearDepth(1.0);
    setup(w, h);

    /* Warm-up frame: first-use costs (thread start, shader compile, page faults). */
    frame(0, w, h);
    glFinish();

    double t0 = bench_now();
    for (int i = 1; i <= frames; i++) {
        frame(i, w, h);
        glFinish();
    }
    double secs = bench_now() - t0;
    double nonbg = bench_nonbg(buf, w, h);
    printf("fps %.3f frames %d seconds %.4f nonbg %.4f\n", secs > 0 ? frames / secs : 0.0, frames, secs,
           nonbg);
    fflush(stdout);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}

#endif
