/* lit_spheres: a 5 x 4 grid of lit spheres, 50 x 50 each, as 50
 * GL_TRIANGLE_STRIPs per sphere: 20 * 50 * 100 = 100 000 triangles per
 * frame, each vertex with glNormal3fv + glVertex3fv (immediate mode).
 *
 * Fixed-function lighting with two lights: GL_LIGHT0 a white point light
 * (w = 1) in front of the grid with linear attenuation, GL_LIGHT1 a dimmer
 * directional light from the upper left; white material specular with
 * GL_SHININESS 50, a per-sphere diffuse colour (20 glMaterialfv calls per
 * frame), smooth shading, glFrustum perspective, depth test on (GL_LESS),
 * back faces culled. The lights are fixed in eye space; each frame turns
 * the whole grid a little about the vertical axis (glRotatef by the frame
 * index), so the highlights slide over the spheres. The grid fills most of
 * the window at every size (the frustum follows the aspect ratio).
 * Exercises per-vertex lighting (attenuation, two lights, specular power)
 * on top of the full 3D vertex path and depth-tested fill.
 */
#include "bench.h"
#include <math.h>

#define GX 5
#define GY 4
#define NSPH (GX * GY)
#define SLICES 50
#define STACKS 50
#define NV ((SLICES + 1) * 2) /* vertices per strip */

static float *pos; /* NSPH * STACKS * NV * (x, y, z), world space */
static float *nrm; /* same layout, unit normals */
static float dif[NSPH][4];

static void setup(int w, int h)
{
    const double pi = 3.14159265358979323846, r = 0.8;
    size_t n = (size_t)NSPH * STACKS * NV * 3;
    pos = bench_alloc(sizeof(float) * n);
    nrm = bench_alloc(sizeof(float) * n);
    for (int s = 0; s < NSPH; s++) {
        double cx = 2.0 * (s % GX) - (GX - 1), cy = 2.0 * (s / GX) - (GY - 1);
        for (int j = 0; j < STACKS; j++)
            for (int i = 0; i <= SLICES; i++)
                for (int k = 0; k < 2; k++) {
                    double t = pi * (j + k) / STACKS, p = 2.0 * pi * i / SLICES;
                    double nv[3] = {sin(t) * sin(p), cos(t), sin(t) * cos(p)};
                    size_t o = (((size_t)s * STACKS + j) * NV + 2 * i + k) * 3;
                    nrm[o + 0] = (float)nv[0];
                    nrm[o + 1] = (float)nv[1];
                    nrm[o + 2] = (float)nv[2];
                    pos[o + 0] = (float)(cx + r * nv[0]);
                    pos[o + 1] = (float)(cy + r * nv[1]);
                    pos[o + 2] = (float)(r * nv[2]);
                }
        dif[s][0] = bench_frange(0.2f, 0.9f);
        dif[s][1] = bench_frange(0.2f, 0.9f);
        dif[s][2] = bench_frange(0.2f, 0.9f);
        dif[s][3] = 1.0f;
    }

    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double aspect = (double)w / (double)h, half_h = 0.46;
    if (aspect < 5.0 / 4.0)
        half_h = 0.46 * (5.0 / 4.0) / aspect; /* keep the width of the grid in view */
    glFrustum(-half_h * aspect, half_h * aspect, -half_h, half_h, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);

    /* Lights in eye space (identity modelview at the call). */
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
        for (int j = 0; j < STACKS; j++) {
            size_t o = ((size_t)s * STACKS + j) * NV * 3;
            const float *p = pos + o, *n = nrm + o;
            glBegin(GL_TRIANGLE_STRIP);
            for (int v = 0; v < NV; v++) {
                glNormal3fv(n + 3 * v);
                glVertex3fv(p + 3 * v);
            }
            glEnd();
        }
    }
}

int main(int argc, char **argv) { return bench_main(argc, argv); }
