/* odd_viewport.c - a perspective scene in an offset viewport, 197x131 buffer.
 *
 * Written for the softgl project.  What it exercises: an odd-sized, non-square
 * buffer (rows not a multiple of any tile size) and a viewport that neither
 * starts at the origin nor fills the buffer: glViewport(7, 5, 173, 111).
 * glClear clears the WHOLE buffer (the viewport does not limit it), and
 * geometry that leaves the view volume is clipped to the viewport, so the
 * border around it must keep the clear colour.  Inside: a checkerboard floor
 * that runs past the viewport edges and into the distance, a smooth
 * pyramid and a flat box standing on it, with depth testing.
 *
 * Usage: odd_viewport OUTPUT.pam */
#include "common.h"

#define VX 7
#define VY 5
#define VW 173
#define VH 111

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 197, 131);

    glClearColor(0.35f, 0.0f, 0.25f, 1.0f); /* what the border must keep */
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glViewport(VX, VY, VW, VH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    {
        /* aspect of the viewport, 60-ish degrees vertical field of view */
        double aspect = (double)VW / (double)VH, n = 0.5, t = 0.3;
        glFrustum(-t * aspect, t * aspect, -t, t, n, 40.0);
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotated(24.0, 1.0, 0.0, 0.0); /* look down a little */
    glRotated(-12.5, 0.0, 1.0, 0.0);
    glTranslated(0.1, -1.5, -1.6);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);

    /* Checkerboard floor, y = 0, x in [-6, 6], z in [-22, 3] (passes under
     * and behind the camera, so it is clipped by the near plane too). */
    glShadeModel(GL_FLAT);
    glBegin(GL_QUADS);
    for (int j = 0; j < 25; j++) {
        for (int i = 0; i < 12; i++) {
            float x = -6.0f + (float)i, z = 3.0f - (float)j;
            if ((i + j) & 1)
                glColor3f(0.85f, 0.85f, 0.8f);
            else
                glColor3f(0.2f, 0.3f, 0.35f);
            glVertex3f(x, 0.0f, z);
            glVertex3f(x + 1.0f, 0.0f, z);
            glVertex3f(x + 1.0f, 0.0f, z - 1.0f);
            glVertex3f(x, 0.0f, z - 1.0f);
        }
    }
    glEnd();

    /* Smooth pyramid: four sides as one GL_TRIANGLE_FAN from the apex. */
    glPushMatrix();
    glTranslatef(-0.8f, 0.0f, -2.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 0.9f);
    glVertex3f(0.0f, 1.8f, 0.0f);
    glColor3f(1.0f, 0.2f, 0.1f);
    glVertex3f(-0.9f, 0.0f, 0.9f);
    glColor3f(0.1f, 1.0f, 0.2f);
    glVertex3f(0.9f, 0.0f, 0.9f);
    glColor3f(0.1f, 0.2f, 1.0f);
    glVertex3f(0.9f, 0.0f, -0.9f);
    glColor3f(1.0f, 0.8f, 0.1f);
    glVertex3f(-0.9f, 0.0f, -0.9f);
    glColor3f(1.0f, 0.2f, 0.1f);
    glVertex3f(-0.9f, 0.0f, 0.9f);
    glEnd();
    glPopMatrix();

    /* Flat box, partly sunk into the floor and pierced by the pyramid's
     * corner; five visible faces as a GL_QUAD_STRIP around plus a lid. */
    glPushMatrix();
    glTranslatef(0.9f, 0.45f, -2.6f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    glScalef(0.8f, 0.6f, 1.1f);
    glShadeModel(GL_FLAT);
    glBegin(GL_QUAD_STRIP);
    glColor3ub(200, 90, 40);
    glVertex3f(-1.0f, -1.0f, 1.0f);
    glVertex3f(-1.0f, 1.0f, 1.0f);
    glVertex3f(1.0f, -1.0f, 1.0f);
    glVertex3f(1.0f, 1.0f, 1.0f);
    glColor3ub(160, 70, 30);
    glVertex3f(1.0f, -1.0f, -1.0f);
    glVertex3f(1.0f, 1.0f, -1.0f);
    glColor3ub(120, 50, 20);
    glVertex3f(-1.0f, -1.0f, -1.0f);
    glVertex3f(-1.0f, 1.0f, -1.0f);
    glColor3ub(180, 80, 35);
    glVertex3f(-1.0f, -1.0f, 1.0f);
    glVertex3f(-1.0f, 1.0f, 1.0f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3ub(240, 150, 80);
    glVertex3f(-1.0f, 1.0f, 1.0f);
    glVertex3f(1.0f, 1.0f, 1.0f);
    glVertex3f(1.0f, 1.0f, -1.0f);
    glVertex3f(-1.0f, 1.0f, -1.0f);
    glEnd();
    glPopMatrix();

    return example_end(&ex);
}
