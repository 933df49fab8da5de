/* light_eight.c - eight lights at once, 256x256.
 *
 * Written for the softgl project.  Checks that GL_MAX_LIGHTS >= 8 (exit
 * status 1 otherwise), then enables GL_LIGHT0 .. GL_LIGHT7, each with its
 * own colour: lights 0-3 directional (w = 0) from the four diagonals in
 * front, lights 4-7 point lights (w = 1) around the objects, 4 and 6 with
 * linear attenuation, all with a specular colour equal to their diffuse.
 * GL_LIGHTi is addressed as GL_LIGHT0 + i.  The objects: a tilted torus
 * (48 x 24) around a sphere (48 x 32), both white-ish and shiny, so each
 * light leaves its own coloured gradient and highlight.
 *
 * Usage: light_eight OUTPUT.pam */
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

/* Torus around the z axis: ring radius R, tube radius r. */
static void torus(double R, double r, int rings, int sides)
{
    for (int i = 0; i < rings; i++) {
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= sides; j++) {
            double v = 2.0 * PI * j / sides;
            for (int k = 1; k >= 0; k--) {
                double u = 2.0 * PI * (i + k) / rings;
                double n[3] = {cos(v) * cos(u), cos(v) * sin(u), sin(v)};
                glNormal3f((float)n[0], (float)n[1], (float)n[2]);
                glVertex3f((float)((R + r * cos(v)) * cos(u)), (float)((R + r * cos(v)) * sin(u)),
                           (float)(r * sin(v)));
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);

    GLint max_lights = 0;
    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    if (max_lights < 8) {
        fprintf(stderr, "light_eight: GL_MAX_LIGHTS = %d < 8\n", (int)max_lights);
        return 1;
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);

    glClearColor(0.03f, 0.03f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    static const GLfloat dark[4] = {0.05f, 0.05f, 0.05f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dark);

    static const GLfloat col[8][4] = {
        {0.55f, 0.1f, 0.1f, 1.0f}, {0.1f, 0.5f, 0.1f, 1.0f}, {0.1f, 0.15f, 0.6f, 1.0f},
        {0.45f, 0.4f, 0.05f, 1.0f}, {0.05f, 0.5f, 0.5f, 1.0f}, {0.5f, 0.1f, 0.5f, 1.0f},
        {0.6f, 0.3f, 0.0f, 1.0f}, {0.25f, 0.25f, 0.25f, 1.0f},
    };
    static const GLfloat pos[8][4] = {
        {-1.0f, 1.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 0.8f, 0.0f}, {1.0f, -1.0f, 1.2f, 0.0f},
        {-1.0f, -1.0f, 0.9f, 0.0f}, {0.0f, 2.2f, 0.6f, 1.0f}, {2.3f, 0.1f, 0.4f, 1.0f},
        {0.2f, -2.1f, 1.0f, 1.0f}, {-2.2f, -0.3f, 1.5f, 1.0f},
    };
    for (int i = 0; i < 8; i++) {
        GLenum light = (GLenum)(GL_LIGHT0 + i);
        glLightfv(light, GL_DIFFUSE, col[i]);
        glLightfv(light, GL_SPECULAR, col[i]);
        glLightfv(light, GL_POSITION, pos[i]); /* eye space = after the camera translate */
        if (i == 4 || i == 6)
            glLightf(light, GL_LINEAR_ATTENUATION, 0.25f);
        glEnable(light);
    }

    static const GLfloat mat[4] = {0.9f, 0.9f, 0.85f, 1.0f};
    static const GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);

    glPushMatrix();
    glRotatef(62.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-18.0f, 0.0f, 1.0f, 0.0f);
    torus(1.05, 0.32, 48, 24);
    glPopMatrix();
    sphere(0.55, 48, 32);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_eight: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
