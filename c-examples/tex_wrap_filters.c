/* tex_wrap_filters.c - every wrap mode x filter x texture environment, 504x408.
 *
 * Written for the softgl project.  A grid of 21 x 17 cells of 24x24 pixels,
 * each a quad in perspective (w = 1 at its bottom edge, 3.5 at its top)
 * whose texture coordinates run from -1.3 to 2.2 in s and -0.7 to 1.9 in t:
 * the bottom of a cell magnifies the texture, the top minifies it, and
 * most of it samples outside [0, 1].  The textures are 8x8 RGBA with a
 * complete mipmap chain (8, 4, 2, 1) of pseudo-random texels, so that any
 * rounding difference shows, and a border colour that is no multiple of
 * 1/255.
 *
 * Rows 0-11 (the first 252 cells), in order: wrap mode (seven: REPEAT,
 * CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER, MIRRORED_REPEAT, s REPEAT with
 * t CLAMP, s MIRRORED_REPEAT with t CLAMP_TO_EDGE) x filter (six min/mag
 * pairs: NEAREST/NEAREST, LINEAR/LINEAR, NEAREST_MIPMAP_NEAREST/LINEAR,
 * LINEAR_MIPMAP_NEAREST/NEAREST, NEAREST_MIPMAP_LINEAR/LINEAR,
 * LINEAR_MIPMAP_LINEAR/LINEAR) x texture environment (six: MODULATE,
 * DECAL, BLEND, ADD, REPLACE, COMBINE INTERPOLATE).  The primary colour
 * varies per vertex.
 * Rows 12-15: LINEAR_MIPMAP_LINEAR/LINEAR with MODULATE on the other
 * internal formats (RGB, LUMINANCE, ALPHA, LUMINANCE_ALPHA, INTENSITY) for
 * each wrap mode; a non-power-of-two 6x5 texture (LINEAR and
 * NEAREST_MIPMAP_LINEAR); a 1D texture (LINEAR, LINEAR_MIPMAP_LINEAR); a
 * 4x4x4 3D texture with r from -0.6 to 1.7 (LINEAR); GL_TEXTURE_LOD_BIAS 0.7.
 * Row 16: a cube map of 4x4 faces, (s, t, r) as the direction, NEAREST and
 * LINEAR for each wrap mode (llvmpipe clamps cube maps to the edge
 * whatever the mode); the 8x8 texture without mipmaps, minified LINEAR and
 * magnified NEAREST, for each wrap mode.
 *
 * Blending is off, so alpha reaches the buffer as the texture function
 * computed it.
 *
 * Usage: tex_wrap_filters OUTPUT.pam */
#include "common.h"

#define W 504
#define H 408
#define CELL 24
#define COLS (W / CELL)

static const GLenum wraps[7][2] = {
    {GL_REPEAT, GL_REPEAT},
    {GL_CLAMP, GL_CLAMP},
    {GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE},
    {GL_CLAMP_TO_BORDER, GL_CLAMP_TO_BORDER},
    {GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT},
    {GL_REPEAT, GL_CLAMP},
    {GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE},
};
static const GLenum filters[6][2] = {
    {GL_NEAREST, GL_NEAREST},
    {GL_LINEAR, GL_LINEAR},
    {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR},
    {GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST},
    {GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR},
    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR},
};
static const GLenum envs[6] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD, GL_REPLACE, GL_COMBINE};
static const GLfloat border[4] = {0.91f, 0.13f, 0.77f, 0.59f};

static int cell_no;

/* Pseudo-random texel bytes: level, texel index and channel mixed. */
static GLubyte texel_byte(int level, int i, int c)
{
    unsigned v = (unsigned)(i * 37 + c * 101 + level * 59 + 11);
    v = v * 2654435761u;
    return (GLubyte)(v >> 24);
}

/* Loads the mipmap chain of a w x h texture (levels down to 1x1). */
static void load_2d(GLenum internal, int w, int h, int mipmapped)
{
    static GLubyte data[8 * 8 * 4];
    for (int level = 0;; level++) {
        for (int i = 0; i < w * h * 4; i++)
            data[i] = texel_byte(level, i / 4, i % 4);
        glTexImage2D(GL_TEXTURE_2D, level, (GLint)internal, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     data);
        if (!mipmapped || (w == 1 && h == 1))
            break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
}

static void params(GLenum target, int wrap, GLenum min, GLenum mag)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)min);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)mag);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)wraps[wrap][0]);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)wraps[wrap][1]);
    glTexParameteri(target, GL_TEXTURE_WRAP_R, (GLint)wraps[wrap][1]);
    glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, border);
}

static void env(GLenum mode)
{
    if (mode == GL_COMBINE) {
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_TEXTURE);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_ADD_SIGNED);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    } else {
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)mode);
    }
}

/* The next cell's quad: perspective, w from 1 (bottom) to 3.5 (top); the
 * texture coordinates s, t (and r for 3D, along the diagonal). */
static void draw_cell(void)
{
    int c = cell_no++;
    float x0 = (float)(c % COLS * CELL) + 0.37f, y0 = (float)(H - (c / COLS + 1) * CELL) + 0.21f;
    float x1 = x0 + CELL - 1.0f, y1 = y0 + CELL - 1.0f;
    /* Window → clip coordinates of the identity projection. */
    float cx0 = 2.0f * x0 / W - 1.0f, cx1 = 2.0f * x1 / W - 1.0f;
    float cy0 = 2.0f * y0 / H - 1.0f, cy1 = 2.0f * y1 / H - 1.0f;
    const float wt = 3.5f;
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.35f, 0.2f, 0.8f);
    glTexCoord3f(-1.3f, -0.7f, -0.6f);
    glVertex4f(cx0, cy0, 0.0f, 1.0f);
    glColor4f(0.3f, 0.85f, 0.45f, 0.4f);
    glTexCoord3f(2.2f, -0.7f, 0.5f);
    glVertex4f(cx1, cy0, 0.0f, 1.0f);
    glColor4f(0.2f, 0.4f, 0.95f, 1.0f);
    glTexCoord3f(2.2f, 1.9f, 1.7f);
    glVertex4f(cx1 * wt, cy1 * wt, 0.0f, wt);
    glColor4f(1.0f, 1.0f, 0.5f, 0.1f);
    glTexCoord3f(-1.3f, 1.9f, 0.4f);
    glVertex4f(cx0 * wt, cy1 * wt, 0.0f, wt);
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, W, H);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const GLfloat env_color[4] = {0.2f, 0.6f, 0.9f, 0.3f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);

    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    load_2d(GL_RGBA, 8, 8, 1);
    glEnable(GL_TEXTURE_2D);

    /* Rows 0-11: wrap x filter x environment. */
    for (int w = 0; w < 7; w++)
        for (int f = 0; f < 6; f++)
            for (int e = 0; e < 6; e++) {
                params(GL_TEXTURE_2D, w, filters[f][0], filters[f][1]);
                env(envs[e]);
                draw_cell();
            }
    env(GL_MODULATE);

    /* Row 12 on: the other formats (35 cells). */
    static const GLenum formats[5] = {GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_LUMINANCE_ALPHA,
                                      GL_INTENSITY};
    for (int k = 0; k < 5; k++) {
        load_2d(formats[k], 8, 8, 1);
        for (int w = 0; w < 7; w++) {
            params(GL_TEXTURE_2D, w, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
            draw_cell();
        }
    }

    /* Non-power-of-two 6x5 (14 cells). */
    load_2d(GL_RGBA, 6, 5, 1);
    for (int w = 0; w < 7; w++) {
        params(GL_TEXTURE_2D, w, GL_LINEAR, GL_LINEAR);
        draw_cell();
        params(GL_TEXTURE_2D, w, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR);
        draw_cell();
    }

    /* LOD bias on the 8x8 texture (7 cells). */
    load_2d(GL_RGBA, 8, 8, 1);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.7f);
    for (int w = 0; w < 7; w++) {
        params(GL_TEXTURE_2D, w, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
        draw_cell();
    }
    glDisable(GL_TEXTURE_2D);

    /* 1D: 8 texels and its chain (14 cells). */
    GLuint tex1;
    glGenTextures(1, &tex1);
    glBindTexture(GL_TEXTURE_1D, tex1);
    {
        static GLubyte d1[8 * 4];
        for (int level = 0, n = 8; n >= 1; level++, n /= 2) {
            for (int i = 0; i < n * 4; i++)
                d1[i] = texel_byte(level + 5, i / 4, i % 4);
            glTexImage1D(GL_TEXTURE_1D, level, GL_RGBA, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, d1);
        }
    }
    glEnable(GL_TEXTURE_1D);
    for (int w = 0; w < 7; w++) {
        params(GL_TEXTURE_1D, w, GL_LINEAR, GL_LINEAR);
        draw_cell();
        params(GL_TEXTURE_1D, w, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
        draw_cell();
    }
    glDisable(GL_TEXTURE_1D);

    /* 3D: 4x4x4, LINEAR and NEAREST (14 cells). */
    GLuint tex3;
    glGenTextures(1, &tex3);
    glBindTexture(GL_TEXTURE_3D, tex3);
    {
        static GLubyte d3[4 * 4 * 4 * 4];
        for (int i = 0; i < 4 * 4 * 4 * 4; i++)
            d3[i] = texel_byte(9, i / 4, i % 4);
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d3);
    }
    glEnable(GL_TEXTURE_3D);
    for (int w = 0; w < 7; w++) {
        params(GL_TEXTURE_3D, w, GL_LINEAR, GL_LINEAR);
        draw_cell();
        params(GL_TEXTURE_3D, w, GL_NEAREST, GL_NEAREST);
        draw_cell();
    }
    glDisable(GL_TEXTURE_3D);

    /* Cube map, 4x4 faces (14 cells). */
    GLuint texc;
    glGenTextures(1, &texc);
    glBindTexture(GL_TEXTURE_CUBE_MAP, texc);
    {
        static GLubyte dc[4 * 4 * 4];
        for (int f = 0; f < 6; f++) {
            for (int i = 0; i < 4 * 4 * 4; i++)
                dc[i] = texel_byte(10 + f, i / 4, i % 4);
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, GL_RGBA, 4, 4, 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, dc);
        }
    }
    glEnable(GL_TEXTURE_CUBE_MAP);
    for (int w = 0; w < 7; w++) {
        params(GL_TEXTURE_CUBE_MAP, w, GL_NEAREST, GL_NEAREST);
        draw_cell();
        params(GL_TEXTURE_CUBE_MAP, w, GL_LINEAR, GL_LINEAR);
        draw_cell();
    }
    glDisable(GL_TEXTURE_CUBE_MAP);

    /* 8x8 without mipmaps, LINEAR minified, NEAREST magnified (7 cells). */
    glBindTexture(GL_TEXTURE_2D, tex);
    load_2d(GL_RGBA, 8, 8, 0);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.0f);
    glEnable(GL_TEXTURE_2D);
    for (int w = 0; w < 7; w++) {
        params(GL_TEXTURE_2D, w, GL_LINEAR, GL_NEAREST);
        draw_cell();
    }
    glDisable(GL_TEXTURE_2D);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_wrap_filters: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
