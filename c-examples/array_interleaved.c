/* array_interleaved.c - all 14 glInterleavedArrays formats, 320x240.
 *
 * Written for the softgl project.  A 4 x 4 grid of 80 x 60 cells, one per
 * format of GL 1.5 table 2.5 (the last two cells repeat T2F_C4UB_V3F and
 * T4F_C4F_N3F_V4F with a stride larger than the packed one, i.e. padding
 * between elements).  Each cell draws the same wavy 7 x 5 patch with
 * glDrawElements from one interleaved block built byte by byte: texture
 * coordinates first, then colour (4 ubytes, or 3/4 floats), normal, and
 * position, as the table lays them out.  Formats with a normal are lit
 * (colour material tracks the colour), formats with texture coordinates
 * are textured with a checker under GL_MODULATE, formats without colour
 * use the current colour.  The 4-component formats put q = 2 and w = 2
 * into their coordinates (scaled to match), so the projective division
 * shows if it is skipped.
 *
 * Usage: array_interleaved OUTPUT.pam */
#include "common.h"
#include <math.h>
#include <string.h>

#define GX 7
#define GY 5
#define NVERT (GX * GY)
#define NIDX ((GX - 1) * (GY - 1) * 6)

typedef struct {
    GLenum format;
    int tex;   /* texcoord components, 0 = none */
    int color; /* 0 none, 3 or 4 floats, -4 = four ubytes */
    int normal;
    int vert; /* 2, 3 or 4 */
    int pad;  /* extra bytes of stride */
} Format;

static const Format formats[16] = {
    {GL_V2F, 0, 0, 0, 2, 0},
    {GL_V3F, 0, 0, 0, 3, 0},
    {GL_C4UB_V2F, 0, -4, 0, 2, 0},
    {GL_C4UB_V3F, 0, -4, 0, 3, 0},
    {GL_C3F_V3F, 0, 3, 0, 3, 0},
    {GL_N3F_V3F, 0, 0, 1, 3, 0},
    {GL_C4F_N3F_V3F, 0, 4, 1, 3, 0},
    {GL_T2F_V3F, 2, 0, 0, 3, 0},
    {GL_T4F_V4F, 4, 0, 0, 4, 0},
    {GL_T2F_C4UB_V3F, 2, -4, 0, 3, 0},
    {GL_T2F_C3F_V3F, 2, 3, 0, 3, 0},
    {GL_T2F_N3F_V3F, 2, 0, 1, 3, 0},
    {GL_T2F_C4F_N3F_V3F, 2, 4, 1, 3, 0},
    {GL_T4F_C4F_N3F_V4F, 4, 4, 1, 4, 0},
    {GL_T2F_C4UB_V3F, 2, -4, 0, 3, 12},
    {GL_T4F_C4F_N3F_V4F, 4, 4, 1, 4, 8},
};

static unsigned char block[NVERT * 128];
static GLushort idx[NIDX];

static unsigned char *put_f(unsigned char *p, float f)
{
    memcpy(p, &f, sizeof f);
    return p + sizeof f;
}

/* Builds the interleaved block of format f; returns its stride. */
static int build(const Format *f)
{
    unsigned char *p = block;
    unsigned char *start;
    int stride = 0;
    for (int y = 0; y < GY; y++)
        for (int x = 0; x < GX; x++) {
            start = p;
            float s = (float)x / (GX - 1), t = (float)y / (GY - 1);
            float px = -0.8f + 1.6f * s, py = -0.75f + 1.5f * t;
            float pz = 0.25f * sinf(3.0f * s + 2.0f * t);
            float nx = -0.75f * cosf(3.0f * s + 2.0f * t), ny = -0.33f * cosf(3.0f * s + 2.0f * t);
            float nl = sqrtf(nx * nx + ny * ny + 1.0f);
            float col[4] = {0.3f + 0.7f * s, 0.9f - 0.6f * t, 0.4f + 0.5f * s * t, 1.0f};
            if (f->tex) {
                float q = f->tex == 4 ? 2.0f : 1.0f;
                p = put_f(p, 2.0f * s * q);
                p = put_f(p, 1.5f * t * q);
                if (f->tex == 4) {
                    p = put_f(p, 0.0f);
                    p = put_f(p, q);
                }
            }
            if (f->color == -4) {
                for (int k = 0; k < 4; k++)
                    *p++ = (unsigned char)lroundf(col[k] * 255.0f);
            } else {
                for (int k = 0; k < f->color; k++)
                    p = put_f(p, col[k]);
            }
            if (f->normal) {
                p = put_f(p, nx / nl);
                p = put_f(p, ny / nl);
                p = put_f(p, 1.0f / nl);
            }
            float w = f->vert == 4 ? 2.0f : 1.0f;
            p = put_f(p, px * w);
            p = put_f(p, py * w);
            if (f->vert >= 3)
                p = put_f(p, pz * w);
            if (f->vert == 4)
                p = put_f(p, w);
            memset(p, 0xAB, (size_t)f->pad); /* padding the GL must skip */
            p += f->pad;
            stride = (int)(p - start);
        }
    return stride;
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    int k = 0;
    for (int y = 0; y < GY - 1; y++)
        for (int x = 0; x < GX - 1; x++) {
            GLushort a = (GLushort)(y * GX + x), b = (GLushort)(a + GX);
            GLushort q[6] = {a, (GLushort)(a + 1), (GLushort)(b + 1), a, (GLushort)(b + 1), b};
            memcpy(&idx[k], q, sizeof q);
            k += 6;
        }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);

    glClearColor(0.12f, 0.12f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    static const GLfloat dir[4] = {-0.4f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);

    static GLubyte checker[4][4][4];
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 4; x++) {
            GLubyte c = ((x ^ y) & 1) ? 255 : 110;
            checker[y][x][0] = c;
            checker[y][x][1] = c;
            checker[y][x][2] = (GLubyte)(255 - c / 2);
            checker[y][x][3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    glColor4f(0.95f, 0.75f, 0.3f, 1.0f);
    for (int c = 0; c < 16; c++) {
        const Format *f = &formats[c];
        glViewport(80 * (c % 4), 60 * (3 - c / 4), 80, 60);
        int stride = build(f);
        if (f->normal)
            glEnable(GL_LIGHTING);
        else
            glDisable(GL_LIGHTING);
        if (f->tex)
            glEnable(GL_TEXTURE_2D);
        else
            glDisable(GL_TEXTURE_2D);
        glInterleavedArrays(f->format, f->pad ? stride : 0, block);
        glDrawElements(GL_TRIANGLES, NIDX, GL_UNSIGNED_SHORT, idx);
        /* The colour array's data never becomes current (GL 1.5 §2.8). */
        glColor4f(0.95f, 0.75f, 0.3f, 1.0f);
    }

    GLint v;
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
    if (v != 60 + 8) {
        fprintf(stderr, "array_interleaved: GL_VERTEX_ARRAY_STRIDE %d\n", v);
        return 1;
    }
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "array_interleaved: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
