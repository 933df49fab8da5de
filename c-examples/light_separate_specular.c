/* light_separate_specular.c - GL_LIGHT_MODEL_COLOR_CONTROL, 320x240.
 *
 * Written for the softgl project.  Two 160x240 panels with the same three
 * red spheres (coarse 12 x 8, medium 20 x 14, fine 40 x 30) under one white
 * directional light: a strong red diffuse (0.85, 0.04, 0.04), a full white
 * specular with a broad exponent (10), so that diffuse + specular exceeds 1
 * in red over a wide area.  Left: GL_SINGLE_COLOR (the default) - the
 * lighting adds specular to the primary colour per vertex and clamps the
 * sum, then it is interpolated.  Right: GL_SEPARATE_SPECULAR_COLOR - the
 * primary (ambient + diffuse + emission) and the secondary (specular)
 * colours are clamped and interpolated separately and added per fragment.
 * Without texturing the two look alike; they differ inside triangles whose
 * vertices saturate differently (the red ring around each highlight is
 * brighter and rounder on the right, most visibly on the coarse sphere).
 *
 * Usage: light_separate_specular OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846

/* Sphere of radius r at the origin, poles on y, as GL_QUAD_STRIPs
 * (counter-clockwise seen from outside), unit normals. */
static void sphere(double r, int slices, int stacks)
{
    for (int j = 0; j < stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; i++) {
            double p = 2.0 * PI * i / slices;
            for (int k = 0; k < 2; k++) {
                double t = PI * (j + k) / stacks;
                double n[3] = {sin(t) * sin(p), cos(t), sin(t) * cos(p)};
                glNormal3f((float)n[0], (float)n[1], (float)n[2]);
                glVertex3f((float)(r * n[0]), (float)(r * n[1]), (float)(r * n[2]));
            }
        }
        glEnd();
    }
}

static void draw_scene(void)
{
    static const int tess[3][2] = {{12, 8}, {20, 14}, {40, 30}};
    static const float at[3][2] = {{0.0f, 1.08f}, {-0.3f, 0.0f}, {0.25f, -1.08f}};
    for (int k = 0; k < 3; k++) {
        glPushMatrix();
        glTranslatef(at[k][0], at[k][1], 0.0f);
        glRotatef(17.0f + 11.0f * (float)k, 0.0f, 1.0f, 0.0f);
        sphere(0.52, tess[k][0], tess[k][1]);
        glPopMatrix();
    }
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.1, 1.1, -1.65, 1.65, -2.0, 2.0); /* 160:240 */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_SMOOTH);

    static const GLfloat dir[4] = {-0.45f, 0.55f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    static const GLfloat diff[4] = {0.85f, 0.04f, 0.04f, 1.0f};
    static const GLfloat spec[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);

    glViewport(0, 0, 160, 240);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    draw_scene();

    glViewport(160, 0, 160, 240);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    draw_scene();

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_separate_specular: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
