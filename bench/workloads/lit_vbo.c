/* lit_vbo: the lit_spheres scene (a 5 x 4 grid of lit 50 x 50 spheres,
 * 100 000 triangles per frame, two lights with attenuation and specular,
 * depth test, back faces culled, a per-sphere diffuse colour) with each
 * sphere's positions and normals in one GL_ARRAY_BUFFER (interleaved,
 * GL_STATIC_DRAW) and its triangles as GL_UNSIGNED_SHORT indices in a
 * GL_ELEMENT_ARRAY_BUFFER shared by all spheres: one glDrawElements
 * (GL_TRIANGLES) per sphere. Compares the buffer object path with
 * lit_spheres' immediate mode.
 */
#include "bench.h"
#include <math.h>

#define GX 5
#define GY 4
#define NSPH (GX * GY)
#define SLICES 50
#define STACKS 50
#define NVS ((SLICES + 1) * (STACKS + 1)) /* vertices per sphere */
#define NIDX (SLICES * STACKS * 6)

static GLuint vbo[NSPH], ibo;
static float dif[NSPH][4];

static void setup(int w, int h)
{
    const double pi = 3.14159265358979323846, r = 0.8;
    float *v = bench_alloc(sizeof(float) * NVS * 6);
    GLushort *idx = bench_alloc(sizeof(GLushort) * NIDX);
    glGenBuffers(NSPH, vbo);
    for (int s = 0; s < NSPH; s++) {
        double cx = 2.0 * (s % GX) - (GX - 1), cy = 2.0 * (s / GX) - (GY - 1);
        for (int j = 0; j <= STACKS; j++)
            for (int i = 0; i <= SLICES; i++) {
                double t = pi * j / STACKS, p = 2.0 * pi * i / SLICES;
                double nv[3] = {sin(t) * sin(p), cos(t), sin(t) * cos(p)};
                float *o = v + ((size_t)j * (SLICES + 1) + i) * 6;
                o[0] = (float)nv[0];
                o[1] = (float)nv[1];
                o[2] = (float)nv[2];
                o[3] = (float)(cx + r * nv[0]);
                o[4] = (float)(cy + r * nv[1]);
                o[5] = (float)(r * nv[2]);
            }
        glBindBuffer(GL_ARRAY_BUFFER, vbo[s]);
        glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * NVS * 6), v, GL_STATIC_DRAW);
        dif[s][0] = bench_frange(0.2f, 0.9f);
        dif[s][1] = bench_frange(0.2f, 0.9f);
        dif[s][2] = bench_frange(0.2f, 0.9f);
        dif[s][3] = 1.0f;
    }
    /* Counter-clockwise seen from outside, as lit_spheres' strips. */
    int k = 0;
    for (int j = 0; j < STACKS; j++)
        for (int i = 0; i < SLICES; i++) {
            GLushort a = (GLushort)(j * (SLICES + 1) + i), b = (GLushort)(a + SLICES + 1);
            idx[k++] = a;
            idx[k++] = b;
            idx[k++] = (GLushort)(a + 1);
            idx[k++] = (GLushort)(a + 1);
            idx[k++] = b;
            idx[k++] = (GLushort)(b + 1);
        }
    glGenBuffers(1, &ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(sizeof(GLushort) * NIDX), idx, GL_STATIC_DRAW);
    free(v);
    free(idx);

    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double aspect = (double)w / (double)h, half_h = 0.46;
    if (aspect < 5.0 / 4.0)
        half_h = 0.46 * (5.0 / 4.0) / aspect;
    glFrustum(-half_h * aspect, half_h * aspect, -half_h, half_h, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);

    static const GLfloat p0[4] = {1.5f, 1.0f, -4.0f, 1.0f};
    static const GLfloat p1[4] = {-0.5f, 0.7f, 1.0f, 0.0f};
    static const GLfloat d1[4] = {0.35f, 0.35f, 0.4f, 1.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.12f);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, d1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, d1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
}

static void frame(int i, int w, int h)
{
    (void)w;
    (void)h;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -10.0f);
    glRotatef(-8.0f + 0.4f * (float)(i % 40), 0.0f, 1.0f, 0.0f);
    for (int s = 0; s < NSPH; s++) {
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, dif[s]);
        glBindBuffer(GL_ARRAY_BUFFER, vbo[s]);
        glNormalPointer(GL_FLOAT, 6 * sizeof(float), (const GLvoid *)0);
        glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), (const GLvoid *)(3 * sizeof(float)));
        glDrawElements(GL_TRIANGLES, NIDX, GL_UNSIGNED_SHORT, (const GLvoid *)0);
    }
}

int main(int argc, char **argv) { return bench_main(argc, argv); }
