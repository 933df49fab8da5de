/* light_attenuation.c - point-light distance attenuation, 320x240.
 *
 * Written for the softgl project.  Four 160x120 panels (one glViewport
 * each) show the same perspective scene: a finely tessellated floor (32 x 32
 * quads, normal +y, matte) with three shiny spheres, lit by a white point light
 * (GL_POSITION w = 1) hanging just above the floor, marked by a small unlit
 * yellow sphere.  The panels differ only in the attenuation
 * 1 / (kc + kl d + kq d^2), d = eye-space distance light-vertex:
 *
 *   top left:     kc = 1.6            (uniformly dimmer, no falloff)
 *   top right:    kl = 0.7            (1/d: bright near the light, > 1 there)
 *   bottom left:  kq = 0.6            (1/d^2: a small bright pool)
 *   bottom right: kc = 0.3, kl = 0.2, kq = 0.15
 *
 * The light position is specified after the camera transform, so it is
 * stored in eye space.  The floor is everywhere in front of the light
 * (n.l > 0), so every floor vertex shows the attenuation directly.
 *
 * Usage: light_attenuation OUTPUT.pam */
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

/* The floor y = 0, x and z in [-4, 4], as n x n quads facing up. */
static void floor_grid(int n)
{
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (int j = 0; j < n; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= n; i++) {
            float x = -4.0f + 8.0f * (float)i / (float)n;
            glVertex3f(x, 0.0f, -4.0f + 8.0f * (float)(j + 1) / (float)n);
            glVertex3f(x, 0.0f, -4.0f + 8.0f * (float)j / (float)n);
        }
        glEnd();
    }
}

static void draw_panel(int px, int py, float kc, float kl, float kq)
{
    static const GLfloat light_pos[4] = {0.4f, 1.1f, 0.3f, 1.0f};
    static const GLfloat floor_col[4] = {0.6f, 0.6f, 0.56f, 1.0f};
    static const GLfloat ball_col[3][4] = {
        {0.9f, 0.25f, 0.2f, 1.0f}, {0.2f, 0.8f, 0.3f, 1.0f}, {0.3f, 0.4f, 0.95f, 1.0f}};
    static const GLfloat ball_pos[3][3] = {{-1.6f, 0.6f, -0.8f}, {1.5f, 0.5f, -1.5f}, {-0.3f, 0.4f, 1.8f}};

    glViewport(px, py, 160, 120);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.3f, -8.0f);
    glRotatef(38.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-12.0f, 0.0f, 1.0f, 0.0f);

    glEnable(GL_LIGHTING);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos); /* transformed to eye space now */
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, kc);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, kl);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, kq);

    static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    static const GLfloat spec[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_col);
    glMaterialfv(GL_FRONT, GL_SPECULAR, black); /* matte floor */
    floor_grid(32);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    for (int k = 0; k < 3; k++) {
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ball_col[k]);
        glPushMatrix();
        glTranslatef(ball_pos[k][0], ball_pos[k][1], ball_pos[k][2]);
        sphere(ball_pos[k][1], 32, 24);
        glPopMatrix();
    }

    /* The light itself: a small unlit marker. */
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 0.95f, 0.3f);
    glPushMatrix();
    glTranslatef(light_pos[0], light_pos[1], light_pos[2]);
    sphere(0.08, 12, 8);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.4, 0.4, -0.3, 0.3, 1.0, 30.0);

    glClearColor(0.05f, 0.05f, 0.11f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);

    draw_panel(0, 120, 1.6f, 0.0f, 0.0f);
    draw_panel(160, 120, 0.0f, 0.7f, 0.0f);
    draw_panel(0, 0, 0.0f, 0.0f, 0.6f);
    draw_panel(160, 0, 0.3f, 0.2f, 0.15f);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_attenuation: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
