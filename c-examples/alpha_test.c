/* alpha_test.c - the alpha test, 320x240.
 *
 * Written for the softgl project.  Top half: foliage-style cutouts, the
 * classic use: a 32x32 RGBA texture of leaf blobs (alpha 1 inside, 0
 * outside, soft 8-bit edges; GL_NEAREST) on overlapping quads at several depths with
 * the depth test on, drawn front to back with glAlphaFunc(GL_GREATER, 0.5)
 * so the holes neither draw nor write depth (the quads behind show
 * through).  Bottom half: eight strips, one per comparison function, each
 * a quad whose vertex alpha ramps 0 -> 1 across it, tested against a
 * reference of 0.4 (GL_EQUAL against 0.6 on a quad of constant alpha
 * 0.6).
 *
 * Usage: alpha_test OUTPUT.pam */
#include "common.h"
#include <math.h>

static void leaves_texture(void)
{
    static GLubyte px[32 * 32 * 4];
    static const float blobs[5][3] = {
        {9.3f, 10.1f, 6.2f}, {21.7f, 8.4f, 5.1f}, {15.2f, 20.6f, 7.4f}, {26.1f, 24.3f, 4.3f},
        {5.6f, 25.2f, 3.7f}};
    for (int y = 0; y < 32; y++) {
        for (int x = 0; x < 32; x++) {
            float a = 0.0f;
            for (int b = 0; b < 5; b++) {
                float dx = (float)x + 0.5f - blobs[b][0], dy = (float)y + 0.5f - blobs[b][1];
                float d = blobs[b][2] - sqrtf(dx * dx + dy * dy);
                float v = d > 1.0f ? 1.0f : (d < 0.0f ? 0.0f : d);
                if (v > a)
                    a = v;
            }
            GLubyte *p = px + 4 * (y * 32 + x);
            p[0] = (GLubyte)(40 + 5 * x);
            p[1] = (GLubyte)(120 + 4 * y);
            p[2] = 30;
            p[3] = (GLubyte)(a * 255.0f + 0.5f);
        }
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    /* NEAREST: with LINEAR filtering under the alpha test llvmpipe
     * filters differently from its usual 8-bit path (see the issue
     * notes); this scene is about the test itself. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

/* A perturbed (non-parallelogram) leaf as two explicit triangles split on
 * the 0-2 diagonal: as GL_QUADS the split would be the implementation's
 * choice (Mesa's differs with the batching of consecutive glBegin/glEnd
 * pairs), and it shows in the texture coordinates. */
static void leaf_quad(float x, float y, float z, float s)
{
    const float v[4][5] = {{0, 0, x, y, z},
                           {1, 0, x + s, y + 0.07f * s, z},
                           {1, 1, x + s * 0.93f, y + s, z},
                           {0, 1, x - 0.05f * s, y + s * 0.96f, z}};
    static const int order[6] = {0, 1, 2, 0, 2, 3};
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 6; k++) {
        const float *p = v[order[k]];
        glTexCoord2f(p[0], p[1]);
        glVertex3f(p[2], p[3], p[4]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    glClearColor(0.15f, 0.2f, 0.35f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 240, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Top: cutout leaves, front to back. */
    leaves_texture();
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    for (int i = 0; i < 9; i++) {
        float x = 8.37f + 33.1f * (float)i, y = 128.21f + (float)((i * 37) % 40);
        leaf_quad(x, y, 5.0f - (float)i, 70.0f - 2.0f * (float)i);
    }
    for (int i = 0; i < 6; i++)
        leaf_quad(20.6f + 50.3f * (float)i, 150.4f, -6.0f - (float)i, 90.0f);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_DEPTH_TEST);

    /* Bottom: every comparison function against a vertex-alpha ramp. */
    for (int f = 0; f < 8; f++) {
        float y0 = 4.3f + 14.6f * (float)f, y1 = y0 + 12.0f;
        int equal = funcs[f] == GL_EQUAL;
        glAlphaFunc(funcs[f], equal ? 0.6f : 0.4f);
        glBegin(GL_QUADS);
        glColor4f(0.9f, 0.8f, 0.2f, equal ? 0.6f : 0.0f);
        glVertex2f(10.3f, y0);
        glColor4f(0.2f, 0.8f, 0.9f, equal ? 0.6f : 1.0f);
        glVertex2f(310.6f, y0);
        glVertex2f(310.6f, y1);
        glColor4f(0.9f, 0.8f, 0.2f, equal ? 0.6f : 0.0f);
        glVertex2f(10.3f, y1);
        glEnd();
    }
    glDisable(GL_ALPHA_TEST);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "alpha_test: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
