/* pixel_errors.c - the error Mesa (llvmpipe) records for each format x type
 * pair of glReadPixels, glDrawPixels, glTexImage2D (internal format GL_RGBA8,
 * and GL_DEPTH_COMPONENT for the depth format) and glGetTexImage (an RGBA8
 * texture). One line per format, one letter per type: . no error,
 * E GL_INVALID_ENUM, O GL_INVALID_OPERATION, V GL_INVALID_VALUE, - not tried.
 * Build: gcc -O1 pixel_errors.c -o /tmp/pixel_errors -lOSMesa -lm */
#include "probe.h"

static const GLenum types[] = {
    GL_UNSIGNED_BYTE, GL_BYTE, GL_BITMAP, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT,
    GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV,
    GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1,
    GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV,
    GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV, GL_DOUBLE, 0x1234,
};
#define NT (sizeof types / sizeof types[0])
static const struct { GLenum f; const char *n; } formats[] = {
    {GL_COLOR_INDEX, "COLOR_INDEX"}, {GL_STENCIL_INDEX, "STENCIL_INDEX"}, {GL_DEPTH_COMPONENT, "DEPTH_COMPONENT"},
    {GL_RED, "RED"}, {GL_GREEN, "GREEN"}, {GL_BLUE, "BLUE"}, {GL_ALPHA, "ALPHA"}, {GL_RGB, "RGB"},
    {GL_RGBA, "RGBA"}, {GL_BGR, "BGR"}, {GL_BGRA, "BGRA"}, {GL_LUMINANCE, "LUMINANCE"},
    {GL_LUMINANCE_ALPHA, "LUMINANCE_ALPHA"}, {GL_RGBA8, "RGBA8 (bad)"}, {0x1234, "0x1234 (bad)"},
};
static uint8_t buf[1 << 16];

static char code(void)
{
    switch (glGetError()) {
    case GL_NO_ERROR: return '.';
    case GL_INVALID_ENUM: return 'E';
    case GL_INVALID_OPERATION: return 'O';
    case GL_INVALID_VALUE: return 'V';
    default: return '?';
    }
}

int main(void)
{
    setvbuf(stdout, NULL, _IONBF, 0);
    probe_init();
    GLuint t;
    glGenTextures(1, &t);
    printf("types: UB B BITMAP US S UI I F 332 233R 565 565R 4444 4444R 5551 1555R 8888 8888R 1010102 2101010R DOUBLE 0x1234\n");
    const char *cmds[] = {"glReadPixels", "glDrawPixels", "glTexImage2D", "glGetTexImage"};
    for (int c = 0; c < 4; c++) {
        printf("== %s ==\n", cmds[c]);
        for (unsigned fi = 0; fi < sizeof formats / sizeof formats[0]; fi++) {
            GLenum f = formats[fi].f;
            printf("  %-16s ", formats[fi].n);
            for (unsigned ti = 0; ti < NT; ti++) {
                GLenum ty = types[ti];
                char r;
                glGetError();
                /* GL_BITMAP stencil/colour-index data hangs this Mesa once the
                 * arguments are accepted (an endless "Unsupported format/type"
                 * loop), in every command: those pairs pass validation. */
                if (ty == GL_BITMAP && (f == GL_STENCIL_INDEX || f == GL_COLOR_INDEX) && c != 2) {
                    printf("-");
                    continue;
                }
                switch (c) {
                case 0: glReadPixels(0, 0, 1, 1, f, ty, buf); r = code(); break;
                case 1:
                    glRasterPos2i(0, 0);
                    glDrawPixels(1, 1, f, ty, buf);
                    r = code();
                    break;
                case 2:
                    glBindTexture(GL_TEXTURE_2D, t);
                    glTexImage2D(GL_TEXTURE_2D, 0, f == GL_DEPTH_COMPONENT ? GL_DEPTH_COMPONENT : GL_RGBA8, 1, 1, 0, f, ty, buf);
                    r = code();
                    break;
                default:
                    glBindTexture(GL_TEXTURE_2D, t);
                    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
                    glGetError();
                    glGetTexImage(GL_TEXTURE_2D, 0, f, ty, buf);
                    r = code();
                }
                printf("%c", r);
            }
            printf("\n");
        }
    }
    return 0;
}
