/* light_color_material.c - glColorMaterial modes, 320x240.
 *
 * Written for the softgl project.  Six 106x120 panels, each one sphere
 * (40 x 30) under a white directional light.  Panels 1-5 give every vertex
 * its own glColor (rainbow bands around the sphere, darker towards the
 * poles) with GL_COLOR_MATERIAL enabled, each tracking a different
 * parameter of the GL_FRONT material:
 *
 *   top:     AMBIENT_AND_DIFFUSE   DIFFUSE (ambient fixed)   SPECULAR
 *   bottom:  EMISSION (x 0.5)      AMBIENT (strong ambient   state order
 *                                  light, dim fixed diffuse)
 *
 * The untracked parameters keep what glMaterial set.  Panel 6 tests the
 * timing of glColorMaterial: while GL_COLOR_MATERIAL is disabled it
 * selects GL_SPECULAR with a green current colour, then GL_DIFFUSE with a
 * purple one (neither changes the material yet: the highlight stays grey);
 * glEnable(GL_COLOR_MATERIAL) copies the purple into the diffuse at once;
 * glColorMaterial(GL_FRONT, GL_EMISSION) while enabled copies it into the
 * emission too; after glDisable a white glColor changes nothing.  The
 * sphere is purple with a purple glow on its dark side and a grey highlight.
 *
 * Usage: light_color_material OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846

/* Sphere of radius r, poles on y, GL_QUAD_STRIPs (counter-clockwise seen
 * from outside), unit normals; with colour set, a glColor per vertex
 * (scaled by k) before its normal. */
static void sphere(double r, int slices, int stacks, int colour, double k)
{
    for (int j = 0; j < stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; i++) {
            double p = 2.0 * PI * i / slices;
            for (int m = 0; m < 2; m++) {
                double t = PI * (j + m) / stacks;
                double n[3] = {sin(t) * sin(p), cos(t), sin(t) * cos(p)};
                if (colour) {
                    double f = k * (0.45 + 0.55 * sin(t));
                    glColor3f((float)(f * (0.5 + 0.5 * cos(2.0 * p))), (float)(f * (0.5 + 0.5 * cos(2.0 * p - 2.1))),
                              (float)(f * (0.5 + 0.5 * cos(2.0 * p + 2.1))));
                }
                glNormal3f((float)n[0], (float)n[1], (float)n[2]);
                glVertex3f((float)(r * n[0]), (float)(r * n[1]), (float)(r * n[2]));
            }
        }
        glEnd();
    }
}

static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
static const GLfloat grey[4] = {0.25f, 0.25f, 0.25f, 1.0f};

/* Viewport for panel (col, row), row 0 on top, and a neutral material. */
static void panel(int col, int row)
{
    glViewport(1 + 106 * col, 120 * (1 - row), 106, 120);
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT, GL_AMBIENT, grey);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, black);
    glMaterialfv(GL_FRONT, GL_EMISSION, black);
}

static void tracked_sphere(GLenum mode, double k)
{
    glColorMaterial(GL_FRONT, mode);
    glEnable(GL_COLOR_MATERIAL);
    sphere(0.9, 40, 30, 1, k);
    glDisable(GL_COLOR_MATERIAL);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.132, 1.132, -2.0, 2.0); /* 106:120 aspect */
    glMatrixMode(GL_MODELVIEW);

    glClearColor(0.11f, 0.11f, 0.11f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLoadIdentity();
    static const GLfloat dir[4] = {-0.5f, 0.6f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f); /* tilt the spheres, not the light */
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);

    panel(0, 0);
    tracked_sphere(GL_AMBIENT_AND_DIFFUSE, 1.0);

    panel(1, 0);
    static const GLfloat amb_b[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb_b);
    tracked_sphere(GL_DIFFUSE, 1.0);

    panel(2, 0);
    glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
    tracked_sphere(GL_SPECULAR, 1.0);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);

    panel(0, 1);
    tracked_sphere(GL_EMISSION, 0.5);

    panel(1, 1);
    static const GLfloat strong_amb[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    static const GLfloat dim[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    glLightfv(GL_LIGHT0, GL_AMBIENT, strong_amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dim);
    tracked_sphere(GL_AMBIENT, 1.0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, black);

    panel(2, 1);
    static const GLfloat spec_f[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec_f);
    glColor3f(0.1f, 1.0f, 0.1f);
    glColorMaterial(GL_FRONT, GL_SPECULAR); /* disabled: specular stays grey */
    glColor3f(0.3f, 0.12f, 0.5f);
    glColorMaterial(GL_FRONT, GL_DIFFUSE); /* still disabled: nothing */
    /* Mesa 22.3 drops the copy glEnable makes below when the tracked
     * parameter was last set by glMaterial and nothing has flushed its
     * vertex state since (panel() set the diffuse); any query flushes it.
     * The spec (§2.14.3) says the material tracks the colour at once, as
     * softgl does either way; the query keeps this scene off that bug. */
    {
        GLfloat flush[4];
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, flush);
    }
    glEnable(GL_COLOR_MATERIAL);           /* diffuse := purple now */
    glColorMaterial(GL_FRONT, GL_EMISSION); /* enabled: emission := purple now */
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(1.0f, 1.0f, 1.0f); /* no longer tracked */
    sphere(0.9, 40, 30, 0, 1.0);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_color_material: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
