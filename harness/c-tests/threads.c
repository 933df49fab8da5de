/* threads.c - two threads, each with its own OSMesa context and buffer,
 * rendering at the same time. Each frame must equal the image the same
 * scene gives when rendered alone on one thread; the current context and
 * the GL error flag are per thread/context (OSMesa: one current context per
 * thread; GL 1.5 §2.5: the error flag belongs to the context).
 *
 * Prints "ok ..." / "FAIL ..." lines and "checks: N failed: M"; exit 0 only
 * when all passed. */
#define _POSIX_C_SOURCE 200809L
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define FRAMES 25

static const int sizes[2][2] = {{96, 64}, {75, 101}};

/* Uniform in [0, 1); an LCG, so that every run draws the same. */
static float next(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (float)(*s >> 8) / 16777216.0f;
}

/* A depth-tested scene of smooth triangles, different for each id. */
static void draw_scene(int id, int w, int h)
{
    uint32_t s = 12345u + 777u * (uint32_t)id;
    int i, k;
#define NEXT() next(&s)
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    glRotatef(20.0f + 15.0f * (float)id, 0.3f, 1, 0.1f);
    glClearColor(0.1f * (float)id, 0.2f, 0.3f, 1);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(id ? GL_FLAT : GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 300; i++) {
        float cx = NEXT() * 4 - 2, cy = NEXT() * 4 - 2, cz = NEXT() * 4 - 2;
        for (k = 0; k < 3; k++) {
            float r = NEXT(), g = NEXT(), b = NEXT();
            float x = cx + NEXT() - 0.5f, y = cy + NEXT() - 0.5f, z = cz + NEXT() - 0.5f;
            glColor3f(r, g, b);
            glVertex3f(x, y, z);
        }
    }
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 40; i++) {
        float g = NEXT(), x = NEXT() * 3 - 1.5f, y = NEXT() * 3 - 1.5f;
        glColor3f(1, g, 0);
        glVertex3f(x, y, 0);
    }
    glEnd();
    glFinish();
#undef NEXT
}

static unsigned char *alloc_buf(int id)
{
    unsigned char *b = calloc((size_t)sizes[id][0] * (size_t)sizes[id][1], 4);
    if (!b) {
        printf("FAIL out of memory\n");
        exit(2);
    }
    return b;
}

/* The reference: scene `id` rendered with nothing else running. */
static unsigned char *render_alone(int id)
{
    unsigned char *b = alloc_buf(id);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, sizes[id][0], sizes[id][1])) {
        printf("FAIL creating the reference context\n");
        exit(2);
    }
    draw_scene(id, sizes[id][0], sizes[id][1]);
    OSMesaDestroyContext(c);
    return b;
}

typedef struct {
    int id;        /* which scene */
    int size_id;   /* which buffer size */
    const unsigned char *ref;
    pthread_barrier_t *start;
    int bad_frames, bad_current, bad_errors, setup_failed;
} Job;

static void *worker(void *arg)
{
    Job *j = arg;
    int w = sizes[j->size_id][0], h = sizes[j->size_id][1], f;
    size_t n = (size_t)w * (size_t)h * 4;
    unsigned char *b = alloc_buf(j->size_id);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, w, h))
        j->setup_failed = 1;
    pthread_barrier_wait(j->start);
    if (j->setup_failed)
        return NULL;
    for (f = 0; f < FRAMES; f++) {
        GLenum e;
        memset(b, 0, n);
        draw_scene(j->id, w, h);
        if (memcmp(b, j->ref, n) != 0)
            j->bad_frames++;
        if (OSMesaGetCurrentContext() != c)
            j->bad_current++;
        /* Thread 0 makes an error every frame; thread 1 must never see one. */
        if (j->size_id == 0)
            glViewport(0, 0, -1, -1);
        e = glGetError();
        if (e != (j->size_id == 0 ? GL_INVALID_VALUE : GL_NO_ERROR))
            j->bad_errors++;
    }
    OSMesaDestroyContext(c);
    free(b);
    return NULL;
}

static void run_pair(int scene0, int scene1, unsigned char *refs[2][2], const char *label)
{
    pthread_t t[2];
    pthread_barrier_t start;
    Job jobs[2];
    int i;
    char what[128];
    pthread_barrier_init(&start, NULL, 2);
    for (i = 0; i < 2; i++) {
        int scene = i == 0 ? scene0 : scene1;
        memset(&jobs[i], 0, sizeof jobs[i]);
        jobs[i].id = scene;
        jobs[i].size_id = i;
        jobs[i].ref = refs[scene][i];
        jobs[i].start = &start;
        if (pthread_create(&t[i], NULL, worker, &jobs[i]) != 0) {
            printf("FAIL pthread_create\n");
            exit(2);
        }
    }
    for (i = 0; i < 2; i++)
        pthread_join(t[i], NULL);
    pthread_barrier_destroy(&start);
    for (i = 0; i < 2; i++) {
        snprintf(what, sizeof what, "%s: thread %d set up its context", label, i);
        CHECK(!jobs[i].setup_failed, what);
        snprintf(what, sizeof what, "%s: thread %d's %d frames equal the single-thread render",
                 label, i, FRAMES);
        CHECK(jobs[i].bad_frames == 0, what);
        snprintf(what, sizeof what, "%s: thread %d's current context stayed its own", label, i);
        CHECK(jobs[i].bad_current == 0, what);
        snprintf(what, sizeof what, "%s: thread %d saw only its own errors", label, i);
        CHECK(jobs[i].bad_errors == 0, what);
    }
}

int main(void)
{
    /* refs[scene][size] */
    unsigned char *refs[2][2];
    int s, z;
    setvbuf(stdout, NULL, _IOLBF, 0);
    for (s = 0; s < 2; s++) {
        for (z = 0; z < 2; z++) {
            /* render_alone uses the buffer size of `z` for scene `s`. */
            unsigned char *b = alloc_buf(z);
            OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
            if (!c || !OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, sizes[z][0], sizes[z][1])) {
                printf("FAIL creating a reference context\n");
                return 2;
            }
            draw_scene(s, sizes[z][0], sizes[z][1]);
            OSMesaDestroyContext(c);
            refs[s][z] = b;
        }
    }
    {
        /* The references are distinct and not blank. */
        unsigned char *again = render_alone(0);
        size_t n = (size_t)sizes[0][0] * sizes[0][1] * 4, i, lit = 0;
        CHECK(memcmp(again, refs[0][0], n) == 0, "rendering alone is repeatable");
        CHECK(memcmp(refs[0][0], refs[1][0], n) != 0, "the two scenes differ");
        for (i = 0; i < n; i += 4)
            lit += refs[0][0][i] != refs[0][0][0] || refs[0][0][i + 1] != refs[0][0][1];
        CHECK(lit > n / 16, "the scene covers a good part of the image");
        free(again);
    }
    CHECK(OSMesaGetCurrentContext() == NULL, "main thread has no context while workers run");
    run_pair(0, 1, refs, "different scenes");
    run_pair(1, 0, refs, "swapped scenes");
    run_pair(0, 0, refs, "same scene");
    for (s = 0; s < 2; s++)
        for (z = 0; z < 2; z++)
            free(refs[s][z]);
    return check_summary();
}
