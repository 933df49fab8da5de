/* state_ops.c - scissor, colour mask, depth mask, depth functions, culling; 240x160.
 *
 * Written for the softgl project.  What it exercises, one 40x40 cell each
 * (6 columns x 4 rows, row 3 at the top):
 *   row 3: scissored glClear | scissored triangle | colour mask (no green) |
 *          colour mask (alpha only) | glDepthMask(GL_FALSE) |
 *          scissored depth clear to 0.25 then a quad at depth 0.5 over it
 *   row 2: culling - GL_BACK/GL_CCW | GL_BACK/GL_CW | GL_FRONT/GL_CCW |
 *          GL_FRONT_AND_BACK (only the line survives) | culled quads and
 *          polygons | culling disabled (everything drawn)
 *   rows 1-0: the eight depth functions NEVER, LESS, EQUAL, LEQUAL, GREATER,
 *          NOTEQUAL, GEQUAL, ALWAYS: a reference square tilted in depth is
 *          drawn with GL_LESS, then a flat test quad at mid depth with the
 *          function under test (for GL_EQUAL the reference square itself is
 *          drawn again, same vertices in the same order, which must give the
 *          same depths) | depth test disabled | glRect with depth
 * Orthographic projection, glOrtho(0, 240, 0, 160, -1, 1): an eye-space z
 * of +1 is the near plane (window depth 0), -1 the far plane (depth 1).
 *
 * Usage: state_ops OUTPUT.pam */
#include "common.h"

#define CELL 40

/* Bottom-left corner of cell (col, row), row 0 at the bottom. */
static int cx(int col) { return col * CELL; }
static int cy(int row) { return row * CELL; }

/* An axis-aligned quad at constant depth z in cell (col,row), inset by m. */
static void quad(int col, int row, float m0, float m1, float z)
{
    float x = (float)cx(col), y = (float)cy(row);
    glBegin(GL_QUADS);
    glVertex3f(x + m0, y + m0, z);
    glVertex3f(x + m1, y + m0, z);
    glVertex3f(x + m1, y + m1, z);
    glVertex3f(x + m0, y + m1, z);
    glEnd();
}

/* Two triangles in a cell: the left one counter-clockwise, the right one
 * clockwise (as seen on screen). */
static void ccw_and_cw(int col, int row)
{
    float x = (float)cx(col), y = (float)cy(row);
    glBegin(GL_TRIANGLES);
    glColor3f(0.2f, 0.9f, 0.3f); /* CCW */
    glVertex2f(x + 3.0f, y + 4.0f);
    glVertex2f(x + 18.0f, y + 6.0f);
    glVertex2f(x + 9.0f, y + 35.0f);
    glColor3f(0.9f, 0.3f, 0.2f); /* CW */
    glVertex2f(x + 22.0f, y + 5.0f);
    glVertex2f(x + 28.0f, y + 35.0f);
    glVertex2f(x + 37.0f, y + 4.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = {
        GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS,
    };
    Example ex = example_begin(argc, argv, 240, 160);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 240.0, 0.0, 160.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* ---- row 3 ---- */
    /* Scissored clear: only the scissor box takes the new clear colour. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(cx(0) + 5, cy(3) + 8, 27, 25);
    glClearColor(0.1f, 0.4f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* Scissored triangle: a big triangle, only a 22x28 box of it drawn. */
    glScissor(cx(1) + 9, cy(3) + 6, 22, 28);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.8f, 0.0f);
    glVertex2f((float)cx(1) - 10.0f, (float)cy(3) - 10.0f);
    glColor3f(0.0f, 0.8f, 1.0f);
    glVertex2f((float)cx(1) + 50.0f, (float)cy(3) + 5.0f);
    glColor3f(1.0f, 0.0f, 0.8f);
    glVertex2f((float)cx(1) + 20.0f, (float)cy(3) + 50.0f);
    glEnd();
    glDisable(GL_SCISSOR_TEST);

    /* Colour mask without green: a white quad comes out magenta. */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    quad(2, 3, 4.0f, 36.0f, 0.0f);
    /* Colour mask alpha only: colour untouched, alpha becomes 0.25 (64). */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glColor4f(1.0f, 1.0f, 1.0f, 0.25f);
    quad(3, 3, 4.0f, 36.0f, 0.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    /* Depth mask: a near quad drawn without writing depth, then a far quad
     * overlapping it still wins. */
    glDepthMask(GL_FALSE);
    glColor3f(0.9f, 0.9f, 0.2f);
    quad(4, 3, 3.0f, 26.0f, 0.8f);
    glDepthMask(GL_TRUE);
    glColor3f(0.2f, 0.5f, 0.9f);
    quad(4, 3, 14.0f, 37.0f, -0.8f);
    /* Scissored depth clear to 0.25 (eye z = +0.5), then a quad at depth
     * 0.5 (z = 0) over the whole cell: hidden inside the cleared box. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(cx(5) + 10, cy(3) + 10, 20, 20);
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glClearDepth(1.0);
    glColor3f(0.8f, 0.4f, 0.1f);
    quad(5, 3, 2.0f, 38.0f, 0.0f);
    glDisable(GL_DEPTH_TEST);

    /* ---- row 2: face culling ---- */
    glShadeModel(GL_FLAT);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    ccw_and_cw(0, 2); /* only the CCW (left) one */
    glFrontFace(GL_CW);
    ccw_and_cw(1, 2); /* only the CW (right) one */
    glFrontFace(GL_CCW);
    glCullFace(GL_FRONT);
    ccw_and_cw(2, 2); /* only the CW one */
    glCullFace(GL_FRONT_AND_BACK);
    ccw_and_cw(3, 2); /* no triangle; lines are never culled: */
    glBegin(GL_LINES);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f((float)cx(3) + 2.5f, (float)cy(2) + 20.5f);
    glVertex2f((float)cx(3) + 37.5f, (float)cy(2) + 22.5f);
    glEnd();
    glCullFace(GL_BACK);
    /* Quads and polygons of both windings; a mirroring modelview
     * (scale x by -1) flips the on-screen winding of the second pair. */
    {
        float x = (float)cx(4), y = (float)cy(2);
        glBegin(GL_QUADS); /* CCW: kept */
        glColor3f(0.3f, 0.8f, 0.8f);
        glVertex2f(x + 2.0f, y + 2.0f);
        glVertex2f(x + 18.0f, y + 2.0f);
        glVertex2f(x + 18.0f, y + 18.0f);
        glVertex2f(x + 2.0f, y + 18.0f);
        glEnd();
        glBegin(GL_POLYGON); /* CW: culled */
        glColor3f(0.8f, 0.8f, 0.3f);
        glVertex2f(x + 22.0f, y + 2.0f);
        glVertex2f(x + 30.0f, y + 18.0f);
        glVertex2f(x + 38.0f, y + 2.0f);
        glEnd();
        glPushMatrix();
        glTranslatef(2.0f * x + 40.0f, 0.0f, 0.0f);
        glScalef(-1.0f, 1.0f, 1.0f); /* x -> (2x + 40) - x: mirror in the cell */
        glBegin(GL_QUADS); /* CCW in object space, CW on screen: culled */
        glColor3f(0.8f, 0.3f, 0.8f);
        glVertex2f(x + 2.0f, y + 22.0f);
        glVertex2f(x + 18.0f, y + 22.0f);
        glVertex2f(x + 18.0f, y + 38.0f);
        glVertex2f(x + 2.0f, y + 38.0f);
        glEnd();
        glBegin(GL_POLYGON); /* CW in object space, CCW on screen: kept */
        glColor3f(0.9f, 0.5f, 0.2f);
        glVertex2f(x + 22.0f, y + 22.0f);
        glVertex2f(x + 30.0f, y + 38.0f);
        glVertex2f(x + 38.0f, y + 22.0f);
        glEnd();
        glPopMatrix();
    }
    glDisable(GL_CULL_FACE);
    ccw_and_cw(5, 2); /* both */

    /* ---- rows 1 and 0: depth functions ---- */
    glEnable(GL_DEPTH_TEST);
    for (int i = 0; i < 8; i++) {
        int col = i % 6, row = 1 - i / 6;
        float x = (float)cx(col), y = (float)cy(row);
        /* reference: depth from near (z = 0.9, left) to far (z = -0.9, right) */
        glDepthFunc(GL_LESS);
        glShadeModel(GL_SMOOTH);
        glBegin(GL_QUADS);
        glColor3f(0.1f, 0.3f, 0.9f);
        glVertex3f(x + 3.0f, y + 3.0f, 0.9f);
        glColor3f(0.1f, 0.9f, 0.3f);
        glVertex3f(x + 37.0f, y + 3.0f, -0.9f);
        glVertex3f(x + 37.0f, y + 37.0f, -0.9f);
        glColor3f(0.1f, 0.3f, 0.9f);
        glVertex3f(x + 3.0f, y + 37.0f, 0.9f);
        glEnd();
        glDepthFunc(funcs[i]);
        glColor3f(1.0f, 0.6f, 0.1f);
        if (funcs[i] == GL_EQUAL) {
            glBegin(GL_QUADS);
            glVertex3f(x + 3.0f, y + 3.0f, 0.9f);
            glVertex3f(x + 37.0f, y + 3.0f, -0.9f);
            glVertex3f(x + 37.0f, y + 37.0f, -0.9f);
            glVertex3f(x + 3.0f, y + 37.0f, 0.9f);
            glEnd();
        } else {
            quad(col, row, 10.0f, 30.0f, 0.0f);
        }
    }
    /* Depth test disabled: a far quad is drawn over a near one anyway. */
    glDepthFunc(GL_LESS);
    glColor3f(0.9f, 0.2f, 0.6f);
    quad(2, 0, 4.0f, 28.0f, 0.9f);
    glDisable(GL_DEPTH_TEST);
    glColor3f(0.2f, 0.9f, 0.6f);
    quad(2, 0, 12.0f, 36.0f, -0.9f);
    /* glRect draws at z = 0: with GL_LESS it loses against a nearer quad. */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.6f, 0.6f, 0.9f);
    quad(3, 0, 14.0f, 36.0f, 0.5f);
    glColor3f(0.9f, 0.6f, 0.6f);
    glRectf((float)cx(3) + 4.0f, (float)cy(0) + 4.0f, (float)cx(3) + 26.0f, (float)cy(0) + 26.0f);
    glDisable(GL_DEPTH_TEST);

    return example_end(&ex);
}
