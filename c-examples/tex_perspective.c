/* tex_perspective.c - perspective-correct texturing and projective q, 320x240.
 *
 * Written for the softgl project.  Top: a 200 x 200 floor quad, repeating a
 * 32x32 checker every 0.5 units (4-texel squares, a red grid line every 8
 * texels, hand-built box-filtered mip chain, GL_LINEAR_MIPMAP_LINEAR), seen
 * from 0.35 units above it at a grazing angle and turned 33 degrees, so the
 * checker lines must stay straight and converge to vanishing points over
 * a few hundred repeats; a wall quad 2 units high recedes along the left side.
 *
 * Bottom, in an orthographic view, the same texture (LINEAR, level 0 only
 * via GL_TEXTURE_MAX_LEVEL 0) on three quads:
 *   - a trapezoid with plain (s, t) and q = 1: interpolated affinely per
 *     triangle, the grid bends along the quad's diagonal;
 *   - the same trapezoid with glTexCoord4f(s*q, t*q, 0, q), q = the relative
 *     width of its edge (0.4 at the top): the grid is a straight
 *     perspective image of a square;
 *   - a square with q = 1, 0.5, 2 and 1.3 at its corners: a projective warp.
 *
 * Usage: tex_perspective OUTPUT.pam */
#include "common.h"

#define TS 32

static void upload_mips(void)
{
    static GLubyte lev[2][TS * TS * 3];
    for (int y = 0; y < TS; y++)
        for (int x = 0; x < TS; x++) {
            GLubyte *p = lev[0] + 3 * (y * TS + x);
            int on = ((x >> 2) ^ (y >> 2)) & 1, line = (x & 7) == 0 || (y & 7) == 0;
            p[0] = line ? 230 : (on ? 240 : 30);
            p[1] = line ? 30 : (on ? 240 : 60);
            p[2] = line ? 30 : (on ? 230 : 90);
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int level = 0, size = TS, cur = 0;; level++, size /= 2, cur ^= 1) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, lev[cur]);
        if (size == 1)
            break;
        const GLubyte *s = lev[cur];
        int h = size / 2;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < h; x++)
                for (int c = 0; c < 3; c++) {
                    int a = 3 * (2 * y * size + 2 * x) + c, b = a + 3 * size;
                    lev[cur ^ 1][3 * (y * h + x) + c] = (GLubyte)((s[a] + s[a + 3] + s[b] + s[b + 3] + 2) / 4);
                }
    }
}

/* Quad with corner positions p and per-corner (s, t, q); proj = 0 sends q = 1. */
static void pquad(const float p[4][2], const float st[4][2], const float q[4], int proj)
{
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        float w = proj ? q[i] : 1.0f;
        glTexCoord4f(st[i][0] * w, st[i][1] * w, 0.0f, w);
        glVertex2fv(p[i]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    upload_mips();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    glClearColor(0.45f, 0.6f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* Top: grazing floor and a wall. */
    glViewport(0, 112, 320, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.2, 0.2, 0.2, 300.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(3.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(33.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(0.0f, -0.35f, 0.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(-200.0f + 0.13f, -200.0f + 0.07f);
    glVertex3f(-100.0f, 0.0f, 100.0f);
    glTexCoord2f(200.0f + 0.13f, -200.0f + 0.07f);
    glVertex3f(100.0f, 0.0f, 100.0f);
    glTexCoord2f(200.0f + 0.13f, 200.0f + 0.07f);
    glVertex3f(100.0f, 0.0f, -100.0f);
    glTexCoord2f(-200.0f + 0.13f, 200.0f + 0.07f);
    glVertex3f(-100.0f, 0.0f, -100.0f);
    glTexCoord2f(0.03f, 0.0f);
    glVertex3f(-3.0f, 0.0f, 1.0f);
    glTexCoord2f(80.03f, 0.0f);
    glVertex3f(-3.0f, 0.0f, -79.0f);
    glTexCoord2f(80.03f, 2.0f);
    glVertex3f(-3.0f, 2.0f, -79.0f);
    glTexCoord2f(0.03f, 2.0f);
    glVertex3f(-3.0f, 2.0f, 1.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* Bottom: q. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glViewport(0, 0, 320, 240);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static const float st[4][2] = {{0.02f, 0.01f}, {1.02f, 0.01f}, {1.02f, 1.01f}, {0.02f, 1.01f}};
    static const float trap[4][2] = {{6.3f, 6.2f}, {100.3f, 6.2f}, {72.1f, 100.7f}, {34.5f, 100.7f}};
    static const float qt[4] = {1.0f, 1.0f, 0.4f, 0.4f};
    pquad(trap, st, qt, 0);
    float trap2[4][2];
    for (int i = 0; i < 4; i++)
        trap2[i][0] = trap[i][0] + 106.0f, trap2[i][1] = trap[i][1];
    pquad(trap2, st, qt, 1);
    static const float sq[4][2] = {{218.4f, 6.2f}, {314.4f, 6.2f}, {314.4f, 102.2f}, {218.4f, 102.2f}};
    static const float qw[4] = {1.0f, 0.5f, 2.0f, 1.3f};
    pquad(sq, st, qw, 1);

    glDeleteTextures(1, &tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_perspective: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
