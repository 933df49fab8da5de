/* errfuzz.c - differential fuzz of GL errors and the state after each call.
 *
 * Usage: errfuzz SEED [CALLS]   (default 3000 calls)
 * Build: cc -O1 -I include errfuzz.c -o errfuzz -lOSMesa
 * Run the same binary on Mesa and on softgl (LD_LIBRARY_PATH pointing at a
 * directory where libOSMesa.so.8 is libsoftgl.so) and diff the outputs.
 *
 * Every call prints its arguments, every error glGetError returns (drained
 * until GL_NO_ERROR) and then each piece of state that changed since the
 * previous call (every glGet pname the context accepts, texture parameters
 * and level parameters, lights, materials, texture env/gen, buffer and
 * query state, which names are lists/textures/buffers/queries, the
 * pointers). Blocks of calls run inside glBegin/glEnd (errors drained after
 * glEnd) and inside glNewList (GL_COMPILE and GL_COMPILE_AND_EXECUTE), so
 * the immediately-executed and compiled commands show (glBegin blocks
 * inside lists only with LISTBEGIN=1 in the environment: Mesa's glEndList
 * crashes on many of those). Mesa also crashes on some sequences (in
 * glEndList, glBitmap, glArrayElement); run.sh compares up to there. */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>

static struct { const char *n; GLenum e; } names[] = {
#include "names.inc"
};
#define NNAMES ((int)(sizeof names / sizeof names[0]))

static uint32_t rng;
static uint32_t nx(void) { rng ^= rng << 13; rng ^= rng >> 17; rng ^= rng << 5; return rng; }
static int pick(int n) { return (int)(nx() % (uint32_t)n); }
#define PICK(a) (a[pick((int)(sizeof(a) / sizeof(a[0])))])

static unsigned char scratch[1 << 26] __attribute__((aligned(64)));
static GLuint selbuf[4096];
static GLfloat fbbuf[4096];

/* ---- values ---- */
static const GLint ints[] = {0, 1, 2, 3, 4, -1, 5, 7, 8, 16, 17, 64, 65, -2, 255, 256, 1024, 1 << 20, 0x7fffffff, (GLint)0x80000000u};
static GLint I(void) { return pick(3) ? ints[pick(12)] : PICK(ints); }
static const GLint smalls[] = {0, 1, 2, 3, 4, 8, -1, 5, 16};
static GLint S(void) { return PICK(smalls); }
static const GLfloat floats[] = {0, 1, -1, 0.5f, 2, 100, -100, 1e6f, 0.25f, 3.7f, -0.5f, 1e30f, 128, 129, 90, 180, 64, 1.5f};
static GLfloat F(void) { return PICK(floats); }
static GLint NAME(void) { return pick(10) ? pick(7) : 1000; }
static const GLint sizes[] = {0, 1, 2, 3, 4, 8, 16, -1, 65, 1 << 20, 5, 1, 2, 4, 8};
static GLint SZ(void) { return PICK(sizes); }
static const GLint levels[] = {0, 0, 0, 1, 2, 3, -1, 12, 13, 14, 20, 1000};
static GLint LV(void) { return PICK(levels); }
static GLint BORDER(void) { static const GLint b[] = {0, 0, 0, 0, 1, 2, -1}; return PICK(b); }

/* ---- enums ---- */
static const GLenum caps[] = {GL_ALPHA_TEST, GL_AUTO_NORMAL, GL_BLEND, GL_CLIP_PLANE0, GL_CLIP_PLANE5, GL_CLIP_PLANE0 + 6, GL_COLOR_LOGIC_OP, GL_COLOR_MATERIAL, GL_CULL_FACE, GL_DEPTH_TEST, GL_DITHER, GL_FOG, GL_INDEX_LOGIC_OP, GL_LIGHT0, GL_LIGHT7, GL_LIGHT0 + 8, GL_LIGHTING, GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_MAP1_COLOR_4, GL_MAP1_VERTEX_3, GL_MAP2_VERTEX_4, GL_MAP2_TEXTURE_COORD_2, GL_MULTISAMPLE, GL_NORMALIZE, GL_POINT_SMOOTH, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_RESCALE_NORMAL, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_Q, GL_COLOR_SUM, GL_COLOR_TABLE, GL_CONVOLUTION_1D, GL_HISTOGRAM, GL_MINMAX, GL_POST_COLOR_MATRIX_COLOR_TABLE, GL_SEPARABLE_2D, GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_INDEX_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_FOG_COORD_ARRAY, GL_SECONDARY_COLOR_ARRAY, 0, GL_LINE_STIPPLE + 1};
static const GLenum texTargets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, GL_PROXY_TEXTURE_1D, GL_PROXY_TEXTURE_2D, GL_PROXY_TEXTURE_3D, GL_PROXY_TEXTURE_CUBE_MAP, GL_TEXTURE_2D + 1, 0};
static const GLenum ifmts[] = {1, 2, 3, 4, 0, 5, GL_RGBA, GL_RGB, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGBA8, GL_RGB5_A1, GL_RGBA4, GL_R3_G3_B2, GL_RGB10_A2, GL_RGBA16, GL_ALPHA4, GL_LUMINANCE12_ALPHA4, GL_INTENSITY16, GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32, GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA, GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_RGB8 + 1};
static const GLenum fmts[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_DEPTH_COMPONENT, GL_RGBA8, 0, GL_BGRA + 1, GL_INTENSITY, };
static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_BITMAP, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV, GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV, GL_DOUBLE, 0, GL_2_BYTES};
static const GLenum texPnames[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R, GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_PRIORITY, GL_TEXTURE_RESIDENT, GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_LOD_BIAS, GL_GENERATE_MIPMAP, GL_DEPTH_TEXTURE_MODE, GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC, GL_TEXTURE_WIDTH, GL_TEXTURE_ENV_MODE, 0, GL_TEXTURE_WRAP_R + 1};
static const GLenum texVals[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT, GL_LUMINANCE, GL_INTENSITY, GL_ALPHA, GL_RED, GL_COMPARE_R_TO_TEXTURE, GL_NONE, GL_LEQUAL, GL_GEQUAL, GL_NEVER, GL_ALWAYS, GL_LESS, GL_TRUE, GL_FALSE, 2, -1, 1000, GL_MODULATE};
static const GLenum lights[] = {GL_LIGHT0, GL_LIGHT1, GL_LIGHT7, GL_LIGHT0 + 8, GL_LIGHT0 - 1, 0};
static const GLenum lightPnames[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION, GL_EMISSION, GL_SHININESS, GL_AMBIENT_AND_DIFFUSE, GL_COLOR_INDEXES, GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR, GL_SINGLE_COLOR, 0, GL_QUADRATIC_ATTENUATION + 1};
static const GLenum faces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT, GL_RIGHT, GL_FRONT_LEFT, GL_NONE, GL_BACK_LEFT, GL_AUX0, 0, GL_FRONT + 5};
static const GLenum funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS, GL_ALWAYS + 1, GL_NEVER - 1, 0};
static const GLenum blends[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE + 1, 2, GL_FUNC_ADD, GL_MIN, GL_MAX, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_LOGIC_OP};
static const GLenum modes[] = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_POLYGON + 1, (GLenum)-1};
static const GLenum matModes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_COLOR, GL_TEXTURE + 1, GL_MODELVIEW - 1, 0};
static const GLenum units[] = {GL_TEXTURE0, GL_TEXTURE1, GL_TEXTURE2, GL_TEXTURE3, GL_TEXTURE0 + 64, GL_TEXTURE0 - 1, 0};
static const GLenum bufTargets[] = {GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_ARRAY_BUFFER - 1, GL_ELEMENT_ARRAY_BUFFER + 1, GL_TEXTURE_2D, 0};
static const GLenum bufUsages[] = {GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY, GL_STATIC_DRAW, GL_STATIC_READ, GL_STATIC_COPY, GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY, GL_STREAM_DRAW + 3, GL_DYNAMIC_COPY + 1, 0};
static const GLenum bufAccess[] = {GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE, GL_READ_WRITE + 1, GL_READ_ONLY - 1, 0};
static const GLenum bufPnames[] = {GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS, GL_BUFFER_MAPPED, GL_BUFFER_MAP_POINTER, GL_BUFFER_SIZE - 1, 0};
static const GLenum queryTargets[] = {GL_SAMPLES_PASSED, GL_SAMPLES_PASSED, GL_SAMPLES_PASSED + 1, 0};
static const GLenum queryPnames[] = {GL_QUERY_RESULT, GL_QUERY_RESULT_AVAILABLE, GL_CURRENT_QUERY, GL_QUERY_COUNTER_BITS, GL_QUERY_RESULT + 2, 0};
static const GLenum storePnames[] = {GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT, GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES, GL_PACK_ALIGNMENT + 1, GL_MAP_COLOR, 0};
static const GLenum transferPnames[] = {GL_MAP_COLOR, GL_MAP_STENCIL, GL_INDEX_SHIFT, GL_INDEX_OFFSET, GL_RED_SCALE, GL_RED_BIAS, GL_GREEN_SCALE, GL_ALPHA_BIAS, GL_DEPTH_SCALE, GL_DEPTH_BIAS, GL_POST_COLOR_MATRIX_RED_SCALE, GL_POST_CONVOLUTION_ALPHA_BIAS, GL_UNPACK_ALIGNMENT, 0, GL_DEPTH_BIAS + 1};
static const GLenum maps[] = {GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A, GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A, GL_PIXEL_MAP_A_TO_A + 1, GL_PIXEL_MAP_I_TO_I - 1, 0};
static const GLenum evalTargets[] = {GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP1_INDEX, GL_MAP1_COLOR_4, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_COLOR_4, GL_MAP2_TEXTURE_COORD_2, GL_MAP2_NORMAL, GL_MAP2_VERTEX_4 + 1, GL_MAP1_VERTEX_4 + 1, 0};
static const GLenum texenvTargets[] = {GL_TEXTURE_ENV, GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_2D, 0};
static const GLenum texenvPnames[] = {GL_TEXTURE_ENV_MODE, GL_TEXTURE_ENV_COLOR, GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_SOURCE0_RGB, GL_SOURCE2_ALPHA, GL_OPERAND0_RGB, GL_OPERAND2_ALPHA, GL_RGB_SCALE, GL_ALPHA_SCALE, GL_TEXTURE_LOD_BIAS, GL_SOURCE0_RGB + 3, GL_OPERAND0_ALPHA + 3, 0};
static const GLenum texenvVals[] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD, GL_COMBINE, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA, GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE1, GL_TEXTURE5, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, 1, 2, 4, 3, GL_TRUE, GL_FALSE, GL_LINEAR};
static const GLenum coords[] = {GL_S, GL_T, GL_R, GL_Q, GL_Q + 1, GL_S - 1, 0};
static const GLenum genPnames[] = {GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE, GL_TEXTURE_GEN_MODE + 1, 0};
static const GLenum genVals[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_NORMAL_MAP, GL_REFLECTION_MAP, GL_OBJECT_LINEAR + 1, 0};
static const GLenum fogPnames[] = {GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_INDEX, GL_FOG_COLOR, GL_FOG_COORD_SRC, GL_FOG_COORD_SRC + 1, GL_FOG_COLOR + 1, 0};
static const GLenum fogVals[] = {GL_LINEAR, GL_EXP, GL_EXP2, GL_FOG_COORD, GL_FRAGMENT_DEPTH, GL_EXP2 + 1, 0, 1};
static const GLenum hints[] = {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT, GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT, GL_TEXTURE_COMPRESSION_HINT, GL_FOG_HINT + 1, 0};
static const GLenum hintVals[] = {GL_FASTEST, GL_NICEST, GL_DONT_CARE, GL_NICEST + 1, 0};
static const GLenum stencilOps[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP, GL_DECR + 1, 1, 0};
static const GLenum logicOps[] = {GL_CLEAR, GL_AND, GL_COPY, GL_XOR, GL_SET, GL_NOOP, GL_INVERT, GL_SET + 1, GL_CLEAR - 1, 0};
static const GLenum polyModes[] = {GL_POINT, GL_LINE, GL_FILL, GL_FILL + 1, GL_POINT - 1, 0};
static const GLenum shade[] = {GL_FLAT, GL_SMOOTH, GL_SMOOTH + 1, GL_CW, GL_CCW, GL_CCW + 1, GL_CW - 1, 0};
static const GLenum copyTypes[] = {GL_COLOR, GL_DEPTH, GL_STENCIL, GL_STENCIL + 1, GL_COLOR - 1, 0, GL_RGBA};
static const GLenum renderModes[] = {GL_RENDER, GL_SELECT, GL_FEEDBACK, GL_RENDER, GL_FEEDBACK + 1, GL_RENDER - 1, 0};
static const GLenum fbTypes[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE + 1, GL_2D - 1, 0};
static const GLenum arrTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES, 0, GL_BITMAP};
static const GLenum ilFormats[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F, GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F, GL_T4F_C4F_N3F_V4F + 1, GL_V2F - 1, 0};
static const GLenum accumOps[] = {GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD, GL_ADD + 1, GL_ACCUM - 1, 0};
static const GLenum bufs[] = {GL_NONE, GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_BACK_LEFT, GL_BACK_RIGHT, GL_FRONT, GL_BACK, GL_LEFT, GL_RIGHT, GL_FRONT_AND_BACK, GL_AUX0, GL_AUX3, GL_AUX0 + 4, 0x1234};
static const GLenum strings[] = {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS, GL_EXTENSIONS + 1, 0};
static const GLenum ptrPnames[] = {GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER, GL_INDEX_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_POINTER, GL_EDGE_FLAG_ARRAY_POINTER, GL_FOG_COORD_ARRAY_POINTER, GL_SECONDARY_COLOR_ARRAY_POINTER, GL_SELECTION_BUFFER_POINTER, GL_FEEDBACK_BUFFER_POINTER, GL_VERTEX_ARRAY, 0};
static const GLenum listTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES, GL_DOUBLE, GL_4_BYTES + 1, 0};
static const GLenum listModes[] = {GL_COMPILE, GL_COMPILE_AND_EXECUTE, GL_COMPILE_AND_EXECUTE + 1, GL_COMPILE - 1, 0};
static const GLenum pointPnames[] = {GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE, GL_POINT_DISTANCE_ATTENUATION, GL_POINT_SIZE, GL_POINT_SIZE_MIN - 1, 0};
static const GLenum colorMatParams[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE, GL_SHININESS, GL_POSITION, 0};

/* all the pools, for "an enum valid for another call" */
static const GLenum *pools[] = {caps, texTargets, ifmts, fmts, types, texPnames, texVals, lights, lightPnames, faces, funcs, blends, modes, matModes, units, bufTargets, bufUsages, bufAccess, bufPnames, queryTargets, queryPnames, storePnames, transferPnames, maps, evalTargets, texenvTargets, texenvPnames, texenvVals, coords, genPnames, genVals, fogPnames, fogVals, hints, hintVals, stencilOps, logicOps, polyModes, shade, copyTypes, renderModes, fbTypes, arrTypes, ilFormats, accumOps, bufs, strings, ptrPnames, listTypes, listModes, pointPnames};
static const int poolLens[] = {
#define L(a) (int)(sizeof(a) / sizeof(a[0]))
    L(caps), L(texTargets), L(ifmts), L(fmts), L(types), L(texPnames), L(texVals), L(lights), L(lightPnames), L(faces), L(funcs), L(blends), L(modes), L(matModes), L(units), L(bufTargets), L(bufUsages), L(bufAccess), L(bufPnames), L(queryTargets), L(queryPnames), L(storePnames), L(transferPnames), L(maps), L(evalTargets), L(texenvTargets), L(texenvPnames), L(texenvVals), L(coords), L(genPnames), L(genVals), L(fogPnames), L(fogVals), L(hints), L(hintVals), L(stencilOps), L(logicOps), L(polyModes), L(shade), L(copyTypes), L(renderModes), L(fbTypes), L(arrTypes), L(ilFormats), L(accumOps), L(bufs), L(strings), L(ptrPnames), L(listTypes), L(listModes), L(pointPnames)};
static GLenum choose(const GLenum *v, int n)
{
    int r = pick(20);
    if (r == 0) { int p = pick(L(pools)); return pools[p][pick(poolLens[p])]; }
    if (r == 1) return v[pick(n)] + (pick(2) ? 1 : -1);
    return v[pick(n)];
}
#define E(a) choose(a, L(a))

static char desc[512];
static int dlen;
static void D(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    dlen += vsnprintf(desc + dlen, sizeof desc - dlen, fmt, ap);
    if (dlen > (int)sizeof desc - 1) dlen = sizeof desc - 1;
    va_end(ap);
}
static const void *PTR(void)
{
    int r = pick(8);
    if (r == 0) { D(" NULL"); return NULL; }
    D(" scratch");
    return scratch;
}
static GLfloat fv[16];
static GLfloat *FV(int n) { for (int i = 0; i < n; i++) fv[i] = F(); D(" {"); for (int i = 0; i < n; i++) D("%g,", fv[i]); D("}"); return fv; }
static GLint ivv[16];
static GLint *IV(int n) { for (int i = 0; i < n; i++) ivv[i] = I(); D(" {"); for (int i = 0; i < n; i++) D("%d,", ivv[i]); D("}"); return ivv; }
/* ---- state snapshot ---- */
#define MAXK 6000
static char *prevv[MAXK];
static int nk;
static int first_snap = 1;
static void put(const char *key, const char *val)
{
    if (nk >= MAXK) return;
    if (!prevv[nk] || strcmp(prevv[nk], val)) {
        printf("  %s = %s\n", key, val);
        free(prevv[nk]);
        prevv[nk] = strdup(val);
    }
    nk++;
}
static char vbuf[2048];
static int vlen;
static void V(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vlen += vsnprintf(vbuf + vlen, sizeof vbuf - vlen, fmt, ap);
    if (vlen > (int)sizeof vbuf - 1) vlen = sizeof vbuf - 1;
    va_end(ap);
}
static void qerr(void)
{
    GLenum e;
    int n = 0;
    while ((e = glGetError()) != GL_NO_ERROR && n < 8) { V(" err%x", e); n++; }
}
static void fvals(const GLfloat *v, int max)
{
    for (int i = 0; i < max && v[i] != -12345.f; i++) V(" %.6g", v[i]);
}
#define SENT(v, n) for (int i_ = 0; i_ < (n); i_++) (v)[i_] = -12345.f
static int pn_ok[1000];
static const char *tgtname(GLenum t)
{
    switch (t) {
    case GL_TEXTURE_1D: return "1D";
    case GL_TEXTURE_2D: return "2D";
    case GL_TEXTURE_3D: return "3D";
    case GL_TEXTURE_CUBE_MAP: return "CUBE";
    case GL_TEXTURE_CUBE_MAP_POSITIVE_X: return "CUBE+X";
    case GL_PROXY_TEXTURE_2D: return "PROXY2D";
    case GL_PROXY_TEXTURE_1D: return "PROXY1D";
    case GL_PROXY_TEXTURE_3D: return "PROXY3D";
    default: return "?";
    }
}
static const GLenum lvlPnames[] = {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_DEPTH, GL_TEXTURE_BORDER, GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_DEPTH_SIZE, GL_TEXTURE_COMPRESSED};
static const GLenum snapTexP[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R, GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_PRIORITY, GL_TEXTURE_RESIDENT, GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_LOD_BIAS, GL_GENERATE_MIPMAP, GL_DEPTH_TEXTURE_MODE, GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC};
static const char *ptrval(const void *p)
{
    static char b[64];
    const unsigned char *c = p;
    if (!p) return "NULL";
    if (c >= scratch && c < scratch + sizeof scratch) snprintf(b, sizeof b, "scratch+%ld", (long)(c - scratch));
    else if (c >= (unsigned char *)selbuf && c < (unsigned char *)(selbuf + 4096)) snprintf(b, sizeof b, "selbuf+%ld", (long)(c - (unsigned char *)selbuf));
    else if (c >= (unsigned char *)fbbuf && c < (unsigned char *)(fbbuf + 4096)) snprintf(b, sizeof b, "fbbuf+%ld", (long)(c - (unsigned char *)fbbuf));
    else if ((uintptr_t)p < 1 << 24) snprintf(b, sizeof b, "%ld", (long)(uintptr_t)p);
    else snprintf(b, sizeof b, "other");
    return b;
}
static int can_push_client(void)
{
    GLint d = 0, m = 0;
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &d);
    glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &m);
    glGetError();
    return d < m;
}
static void snapshot(void)
{
    static GLfloat v[8192];
    char key[128];
    nk = 0;
    glGetError();
    for (int i = 0; i < NNAMES; i++) {
        if (first_snap) {
            SENT(v, 32);
            glGetFloatv(names[i].e, v);
            pn_ok[i] = glGetError() == GL_NO_ERROR;
            if (pn_ok[i]) printf("  pname %s accepted\n", names[i].n);
        }
        if (!pn_ok[i]) continue;
        /* pointer-valued and varying pnames */
        vlen = 0; vbuf[0] = 0;
        SENT(v, 32);
        glGetFloatv(names[i].e, v);
        qerr();
        fvals(v, 32);
        put(names[i].n, vbuf);
    }
    first_snap = 0;
    static const GLenum tt[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
    for (int t = 0; t < 4; t++)
        for (int p = 0; p < L(snapTexP); p++) {
            vlen = 0; vbuf[0] = 0;
            SENT(v, 32);
            glGetTexParameterfv(tt[t], snapTexP[p], v);
            qerr();
            fvals(v, 32);
            snprintf(key, sizeof key, "texparam %s %#x", tgtname(tt[t]), snapTexP[p]);
            put(key, vbuf);
        }
    static const GLenum lt[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_PROXY_TEXTURE_1D, GL_PROXY_TEXTURE_2D, GL_PROXY_TEXTURE_3D};
    for (int t = 0; t < L(lt); t++)
        for (int l = 0; l < 3; l++) {
            vlen = 0; vbuf[0] = 0;
            for (int p = 0; p < L(lvlPnames); p++) {
                GLint iv = -12345;
                glGetTexLevelParameteriv(lt[t], l, lvlPnames[p], &iv);
                qerr();
                V(" %d", iv);
            }
            snprintf(key, sizeof key, "level %s %d", tgtname(lt[t]), l);
            put(key, vbuf);
        }
    static const GLenum lp[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION};
    static const GLenum ls[] = {GL_LIGHT0, GL_LIGHT1, GL_LIGHT7};
    for (int l = 0; l < 3; l++) {
        vlen = 0; vbuf[0] = 0;
        for (int p = 0; p < L(lp); p++) { SENT(v, 32); glGetLightfv(ls[l], lp[p], v); qerr(); fvals(v, 32); V(" |"); }
        snprintf(key, sizeof key, "light %d", l);
        put(key, vbuf);
    }
    static const GLenum mp[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_COLOR_INDEXES};
    for (int f = 0; f < 2; f++) {
        vlen = 0; vbuf[0] = 0;
        for (int p = 0; p < L(mp); p++) { SENT(v, 32); glGetMaterialfv(f ? GL_BACK : GL_FRONT, mp[p], v); qerr(); fvals(v, 32); V(" |"); }
        put(f ? "material back" : "material front", vbuf);
    }
    static const GLenum ep[] = {GL_TEXTURE_ENV_MODE, GL_TEXTURE_ENV_COLOR, GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB, GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA, GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB, GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA, GL_RGB_SCALE, GL_ALPHA_SCALE};
    vlen = 0; vbuf[0] = 0;
    for (int p = 0; p < L(ep); p++) { SENT(v, 32); glGetTexEnvfv(GL_TEXTURE_ENV, ep[p], v); qerr(); fvals(v, 32); V(" |"); }
    SENT(v, 32); glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, v); qerr(); fvals(v, 32);
    put("texenv", vbuf);
    for (int c = 0; c < 4; c++) {
        vlen = 0; vbuf[0] = 0;
        static const GLenum gp[] = {GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE};
        for (int p = 0; p < 3; p++) { SENT(v, 32); glGetTexGenfv(GL_S + c, gp[p], v); qerr(); fvals(v, 32); V(" |"); }
        snprintf(key, sizeof key, "texgen %d", c);
        put(key, vbuf);
    }
    static const GLenum bt[] = {GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER};
    for (int b = 0; b < 2; b++) {
        vlen = 0; vbuf[0] = 0;
        static const GLenum bp[] = {GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS, GL_BUFFER_MAPPED};
        for (int p = 0; p < 4; p++) { GLint iv = -12345; glGetBufferParameteriv(bt[b], bp[p], &iv); qerr(); V(" %d", iv); }
        void *ptr = (void *)1;
        glGetBufferPointerv(bt[b], GL_BUFFER_MAP_POINTER, &ptr);
        qerr();
        V(" %s", ptr == (void *)1 ? "unset" : ptr ? "mapped" : "NULL");
        snprintf(key, sizeof key, "buffer %#x", bt[b]);
        put(key, vbuf);
    }
    vlen = 0; vbuf[0] = 0;
    { GLint iv = -12345; glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &iv); qerr(); V(" cur %d", iv); }
    { GLint iv = -12345; glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &iv); qerr(); V(" bits %d", iv); }
    put("query", vbuf);
    vlen = 0; vbuf[0] = 0;
    for (GLuint n = 0; n < 8; n++) V(" %d%d%d%d", glIsList(n), glIsTexture(n), glIsBuffer(n), glIsQuery(n));
    V(" %d%d%d%d", glIsList(1000), glIsTexture(1000), glIsBuffer(1000), glIsQuery(1000));
    qerr();
    put("names", vbuf);
    vlen = 0; vbuf[0] = 0;
    for (int p = 0; p < 10; p++) { void *ptr = (void *)1; glGetPointerv(ptrPnames[p], &ptr); qerr(); V(" %s", ptrval(ptr)); }
    put("pointers", vbuf);
    for (int c = 0; c < 2; c++) {
        GLdouble eq[4] = {-9, -9, -9, -9};
        vlen = 0; vbuf[0] = 0;
        glGetClipPlane(GL_CLIP_PLANE0 + c, eq);
        qerr();
        V(" %g %g %g %g", eq[0], eq[1], eq[2], eq[3]);
        snprintf(key, sizeof key, "clip %d", c);
        put(key, vbuf);
    }
    vlen = 0; vbuf[0] = 0;
    for (int m = 0; m < 10; m++) { SENT(v, 32); glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I + m, v); qerr(); V(" %g", v[0]); }
    put("pixelmaps[0]", vbuf);
    {
        GLubyte st[128];
        memset(st, 0xAA, sizeof st);
        vlen = 0; vbuf[0] = 0;
        if (!can_push_client()) goto nostip;
        glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT); /* not compiled: immediate */
        glPixelStorei(GL_PACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ROW_LENGTH, 0); glPixelStorei(GL_PACK_SKIP_ROWS, 0);
        glPixelStorei(GL_PACK_SKIP_PIXELS, 0); glPixelStorei(GL_PACK_LSB_FIRST, 0); glPixelStorei(GL_PACK_SWAP_BYTES, 0);
        if (glGetError() == GL_NO_ERROR) {
            GLint bb = 0;
            glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &bb);
            glGetError();
            if (!bb) glGetPolygonStipple(st);
            glPopClientAttrib();
            qerr();
            unsigned h = 0;
            for (int i = 0; i < 128; i++) h = h * 31 + st[i];
            V(" %08x", h);
        }
    nostip:
        glGetError();
        put("stipple", vbuf);
    }
    static const GLenum em[] = {GL_MAP1_VERTEX_3, GL_MAP1_COLOR_4, GL_MAP2_VERTEX_3, GL_MAP2_TEXTURE_COORD_2};
    for (int m = 0; m < 4; m++) {
        vlen = 0; vbuf[0] = 0;
        SENT(v, 32); glGetMapfv(em[m], GL_ORDER, v); qerr(); fvals(v, 32);
        SENT(v, 32); glGetMapfv(em[m], GL_DOMAIN, v); qerr(); fvals(v, 32);
        SENT(v, 32); glGetMapfv(em[m], GL_COEFF, v); qerr(); fvals(v, 8);
        snprintf(key, sizeof key, "map %#x", em[m]);
        put(key, vbuf);
    }
    /* colour buffer checksum */
    {
        static GLubyte px[32 * 32 * 4];
        vlen = 0; vbuf[0] = 0;
        if (!can_push_client()) goto nopix;
        glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
        glPixelStorei(GL_PACK_ALIGNMENT, 4); glPixelStorei(GL_PACK_ROW_LENGTH, 0); glPixelStorei(GL_PACK_SKIP_ROWS, 0);
        glPixelStorei(GL_PACK_SKIP_PIXELS, 0); glPixelStorei(GL_PACK_SWAP_BYTES, 0);
        vlen = 0; vbuf[0] = 0;
        if (glGetError() == GL_NO_ERROR) {
            GLint bb = 0, rb = 0, mode = 0;
            glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &bb);
            glGetIntegerv(GL_READ_BUFFER, &rb);
            glGetIntegerv(GL_RENDER_MODE, &mode);
            glGetError();
            (void)mode;
            if (!bb && rb != GL_NONE) {
                memset(px, 0, sizeof px);
                glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, px);
                qerr();
                unsigned h = 0;
                for (int i = 0; i < (int)sizeof px; i++) h = h * 31 + px[i];
                V(" %08x", h);
            }
            glPopClientAttrib();
        }
    nopix:
        glGetError();
        put("pixels", vbuf);
    }
}
/* ---- the calls ---- */
static void ret_i(long v) { D(" => %ld", v); }
static GLuint namebuf[8];
static GLuint *NAMES(int n) { D(" {"); for (int i = 0; i < n && i < 8; i++) { namebuf[i] = NAME(); D("%u,", namebuf[i]); } D("}"); return namebuf; }
static GLint CNT(void) { static const GLint c[] = {0, 1, 2, 3, 4, 8, -1, 1, 2, 3}; return PICK(c); }
/* array pointers: client memory, or an offset when a big buffer is bound */
static const void *APTR(void)
{
    GLint bb = 0, sz = 0;
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &bb);
    if (bb) glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &sz);
    glGetError();
    if (bb && sz >= 65536) { D(" off16"); return (const void *)16; }
    D(" scratch");
    return scratch;
}
#define NOPS 200
/* One random call; returns 0 when the op number is unused. */
static int op(int k)
{
    GLenum a, b, c;
    GLint x, y, w, h;
    switch (k) {
    case 0: a = E(caps); D("glEnable %#x", a); glEnable(a); break;
    case 1: a = E(caps); D("glDisable %#x", a); glDisable(a); break;
    case 2: a = E(caps); D("glIsEnabled %#x", a); ret_i(glIsEnabled(a)); break;
    case 3: a = E(caps); D("glEnableClientState %#x", a); glEnableClientState(a); break;
    case 4: a = E(caps); D("glDisableClientState %#x", a); glDisableClientState(a); break;
    case 5: a = E(hints); b = E(hintVals); D("glHint %#x %#x", a, b); glHint(a, b); break;
    case 6: a = E(matModes); D("glMatrixMode %#x", a); glMatrixMode(a); break;
    case 7: D("glPushMatrix"); glPushMatrix(); break;
    case 8: D("glPopMatrix"); glPopMatrix(); break;
    case 9: D("glLoadIdentity"); glLoadIdentity(); break;
    case 10: { GLfloat p, q, r; p = F(); q = F(); r = F(); D("glTranslatef %g %g %g", p, q, r); glTranslatef(p, q, r); } break;
    case 11: { GLfloat p, q, r, s; p = F(); q = F(); r = F(); s = F(); D("glRotatef %g %g %g %g", p, q, r, s); glRotatef(p, q, r, s); } break;
    case 12: { GLfloat p, q, r; p = F(); q = F(); r = F(); D("glScalef %g %g %g", p, q, r); glScalef(p, q, r); } break;
    case 13: { GLfloat v[6]; for (int i = 0; i < 6; i++) v[i] = F(); D("glFrustum %g %g %g %g %g %g", v[0], v[1], v[2], v[3], v[4], v[5]); glFrustum(v[0], v[1], v[2], v[3], v[4], v[5]); } break;
    case 14: { GLfloat v[6]; for (int i = 0; i < 6; i++) v[i] = F(); D("glOrtho %g %g %g %g %g %g", v[0], v[1], v[2], v[3], v[4], v[5]); glOrtho(v[0], v[1], v[2], v[3], v[4], v[5]); } break;
    case 15: D("glLoadMatrixf"); glLoadMatrixf(FV(16)); break;
    case 16: D("glMultTransposeMatrixf"); glMultTransposeMatrixf(FV(16)); break;
    case 17: a = E(units); D("glActiveTexture %#x", a); glActiveTexture(a); break;
    case 18: a = E(units); D("glClientActiveTexture %#x", a); glClientActiveTexture(a); break;
    case 19: { static const GLbitfield bits[] = {GL_ALL_ATTRIB_BITS, GL_CURRENT_BIT, GL_ENABLE_BIT, GL_TEXTURE_BIT, GL_LIGHTING_BIT, GL_COLOR_BUFFER_BIT, GL_TRANSFORM_BIT, GL_VIEWPORT_BIT, GL_PIXEL_MODE_BIT, GL_LIST_BIT, GL_EVAL_BIT, GL_POLYGON_STIPPLE_BIT, GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, 0, 0x80000000u}; a = PICK(bits); D("glPushAttrib %#x", a); glPushAttrib(a); } break;
    case 20: D("glPopAttrib"); glPopAttrib(); break;
    case 21: { static const GLbitfield bits[] = {GL_CLIENT_ALL_ATTRIB_BITS, GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_VERTEX_ARRAY_BIT, 0}; a = PICK(bits); D("glPushClientAttrib %#x", a); glPushClientAttrib(a); } break;
    case 22: D("glPopClientAttrib"); glPopClientAttrib(); break;
    case 23: x = S(); y = S(); w = I(); h = I(); D("glViewport %d %d %d %d", x, y, w, h); glViewport(x, y, w, h); break;
    case 24: x = S(); y = S(); w = I(); h = I(); D("glScissor %d %d %d %d", x, y, w, h); glScissor(x, y, w, h); break;
    case 25: { GLfloat p = F(), q = F(); D("glDepthRange %g %g", p, q); glDepthRange(p, q); } break;
    case 26: { GLfloat p = F(), q = F(), r = F(), s = F(); D("glClearColor %g %g %g %g", p, q, r, s); glClearColor(p, q, r, s); } break;
    case 27: { GLfloat p = F(); D("glClearDepth %g", p); glClearDepth(p); } break;
    case 28: x = I(); D("glClearStencil %d", x); glClearStencil(x); break;
    case 29: { GLfloat p = F(); D("glClearIndex %g", p); glClearIndex(p); } break;
    case 30: { GLfloat p = F(), q = F(), r = F(), s = F(); D("glClearAccum %g %g %g %g", p, q, r, s); glClearAccum(p, q, r, s); } break;
    case 31: { static const GLbitfield bits[] = {GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT, GL_ACCUM_BUFFER_BIT, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, 0, 1, 0x80000000u | GL_COLOR_BUFFER_BIT}; a = PICK(bits); D("glClear %#x", a); glClear(a); } break;
    case 32: { a = E(funcs); GLfloat p = F(); D("glAlphaFunc %#x %g", a, p); glAlphaFunc(a, p); } break;
    case 33: a = E(blends); b = E(blends); D("glBlendFunc %#x %#x", a, b); glBlendFunc(a, b); break;
    case 34: { a = E(blends); b = E(blends); c = E(blends); GLenum d = E(blends); D("glBlendFuncSeparate %#x %#x %#x %#x", a, b, c, d); glBlendFuncSeparate(a, b, c, d); } break;
    case 35: a = E(blends); D("glBlendEquation %#x", a); glBlendEquation(a); break;
    case 36: { GLfloat p = F(), q = F(), r = F(), s = F(); D("glBlendColor %g %g %g %g", p, q, r, s); glBlendColor(p, q, r, s); } break;
    case 37: a = E(funcs); D("glDepthFunc %#x", a); glDepthFunc(a); break;
    case 38: x = I(); D("glDepthMask %d", x); glDepthMask(x); break;
    case 39: a = E(funcs); x = I(); y = I(); D("glStencilFunc %#x %d %d", a, x, y); glStencilFunc(a, x, y); break;
    case 40: a = E(stencilOps); b = E(stencilOps); c = E(stencilOps); D("glStencilOp %#x %#x %#x", a, b, c); glStencilOp(a, b, c); break;
    case 41: x = I(); D("glStencilMask %d", x); glStencilMask(x); break;
    case 42: x = pick(2); y = pick(3); w = pick(2); h = I(); D("glColorMask %d %d %d %d", x, y, w, h); glColorMask(x, y, w, h); break;
    case 43: a = E(logicOps); D("glLogicOp %#x", a); glLogicOp(a); break;
    case 44: a = E(faces); D("glCullFace %#x", a); glCullFace(a); break;
    case 45: a = E(shade); D("glFrontFace %#x", a); glFrontFace(a); break;
    case 46: a = E(shade); D("glShadeModel %#x", a); glShadeModel(a); break;
    case 47: a = E(faces); b = E(polyModes); D("glPolygonMode %#x %#x", a, b); glPolygonMode(a, b); break;
    case 48: { GLfloat p = F(), q = F(); D("glPolygonOffset %g %g", p, q); glPolygonOffset(p, q); } break;
    case 49: { GLfloat p = F(); D("glLineWidth %g", p); glLineWidth(p); } break;
    case 50: x = I(); y = I(); D("glLineStipple %d %d", x, y); glLineStipple(x, y); break;
    case 51: { GLfloat p = F(); D("glPointSize %g", p); glPointSize(p); } break;
    case 52: { a = E(pointPnames); GLfloat p = F(); D("glPointParameterf %#x %g", a, p); glPointParameterf(a, p); } break;
    case 53: a = E(pointPnames); D("glPointParameterfv %#x", a); glPointParameterfv(a, FV(3)); break;
    case 54: { a = E(fogPnames); GLfloat p = F(); D("glFogf %#x %g", a, p); glFogf(a, p); } break;
    case 55: a = E(fogPnames); b = E(fogVals); D("glFogi %#x %#x", a, b); glFogi(a, b); break;
    case 56: a = E(fogPnames); D("glFogfv %#x", a); glFogfv(a, FV(4)); break;
    case 57: { a = E(lights); b = E(lightPnames); GLfloat p = F(); D("glLightf %#x %#x %g", a, b, p); glLightf(a, b, p); } break;
    case 58: a = E(lights); b = E(lightPnames); D("glLightfv %#x %#x", a, b); glLightfv(a, b, FV(4)); break;
    case 59: a = E(lights); b = E(lightPnames); D("glLightiv %#x %#x", a, b); glLightiv(a, b, IV(4)); break;
    case 60: { a = E(lightPnames); GLfloat p = pick(2) ? F() : (GLfloat)E(lightPnames); D("glLightModelf %#x %g", a, p); glLightModelf(a, p); } break;
    case 61: a = E(lightPnames); b = E(lightPnames); D("glLightModeli %#x %#x", a, b); glLightModeli(a, b); break;
    case 62: { a = E(faces); b = E(lightPnames); GLfloat p = F(); D("glMaterialf %#x %#x %g", a, b, p); glMaterialf(a, b, p); } break;
    case 63: a = E(faces); b = E(lightPnames); D("glMaterialfv %#x %#x", a, b); glMaterialfv(a, b, FV(4)); break;
    case 64: a = E(faces); b = E(colorMatParams); D("glColorMaterial %#x %#x", a, b); glColorMaterial(a, b); break;
    case 65: { a = E(lights); b = E(lightPnames); GLfloat v[8]; SENT(v, 8); D("glGetLightfv %#x %#x", a, b); glGetLightfv(a, b, v); D(" =>"); for (int i = 0; i < 8 && v[i] != -12345.f; i++) D(" %g", v[i]); } break;
    case 66: { a = E(faces); b = E(lightPnames); GLint v[8]; for (int i = 0; i < 8; i++) v[i] = -12345; D("glGetMaterialiv %#x %#x", a, b); glGetMaterialiv(a, b, v); D(" =>"); for (int i = 0; i < 8 && v[i] != -12345; i++) D(" %d", v[i]); } break;
    case 67: { a = E(texTargets); b = E(texPnames); GLint v = pick(3) ? (GLint)E(texVals) : I(); D("glTexParameteri %#x %#x %d", a, b, v); glTexParameteri(a, b, v); } break;
    case 68: { a = E(texTargets); b = E(texPnames); GLfloat v = pick(2) ? F() : (GLfloat)E(texVals); D("glTexParameterf %#x %#x %g", a, b, v); glTexParameterf(a, b, v); } break;
    case 69: a = E(texTargets); b = E(texPnames); D("glTexParameterfv %#x %#x", a, b); glTexParameterfv(a, b, FV(4)); break;
    case 70: { a = E(texenvTargets); b = E(texenvPnames); GLint v = pick(4) ? (GLint)E(texenvVals) : I(); D("glTexEnvi %#x %#x %d", a, b, v); glTexEnvi(a, b, v); } break;
    case 71: { a = E(texenvTargets); b = E(texenvPnames); GLfloat v = F(); D("glTexEnvf %#x %#x %g", a, b, v); glTexEnvf(a, b, v); } break;
    case 72: a = E(texenvTargets); b = E(texenvPnames); D("glTexEnvfv %#x %#x", a, b); glTexEnvfv(a, b, FV(4)); break;
    case 73: a = E(coords); b = E(genPnames); c = E(genVals); D("glTexGeni %#x %#x %#x", a, b, c); glTexGeni(a, b, c); break;
    case 74: a = E(coords); b = E(genPnames); D("glTexGenfv %#x %#x", a, b); glTexGenfv(a, b, FV(4)); break;
    case 75: { a = E(texTargets); GLint l = LV(); b = E(ifmts); w = SZ(); GLint bd = BORDER(); c = E(fmts); GLenum t = E(types); D("glTexImage1D %#x %d %#x %d %d %#x %#x", a, l, b, w, bd, c, t); glTexImage1D(a, l, b, w, bd, c, t, PTR()); } break;
    case 76: { a = E(texTargets); GLint l = LV(); b = E(ifmts); w = SZ(); h = pick(2) ? w : SZ(); GLint bd = BORDER(); c = E(fmts); GLenum t = E(types); D("glTexImage2D %#x %d %#x %d %d %d %#x %#x", a, l, b, w, h, bd, c, t); glTexImage2D(a, l, b, w, h, bd, c, t, PTR()); } break;
    case 77: { a = E(texTargets); GLint l = LV(); b = E(ifmts); w = SZ(); h = SZ(); GLint d = SZ(); if (d > 64 || h > 64) d = 1; GLint bd = BORDER(); c = E(fmts); GLenum t = E(types); D("glTexImage3D %#x %d %#x %d %d %d %d %#x %#x", a, l, b, w, h, d, bd, c, t); glTexImage3D(a, l, b, w, h, d, bd, c, t, PTR()); } break;
    case 78: { a = E(texTargets); GLint l = LV(); x = S(); w = S(); c = E(fmts); GLenum t = E(types); D("glTexSubImage1D %#x %d %d %d %#x %#x", a, l, x, w, c, t); glTexSubImage1D(a, l, x, w, c, t, PTR()); } break;
    case 79: { a = E(texTargets); GLint l = LV(); x = S(); y = S(); w = S(); h = S(); c = E(fmts); GLenum t = E(types); D("glTexSubImage2D %#x %d %d %d %d %d %#x %#x", a, l, x, y, w, h, c, t); glTexSubImage2D(a, l, x, y, w, h, c, t, PTR()); } break;
    case 80: { a = E(texTargets); GLint l = LV(); x = S(); y = S(); GLint z = S(); w = S(); h = S(); GLint d = S(); c = E(fmts); GLenum t = E(types); D("glTexSubImage3D %#x %d %d %d %d %d %d %d %#x %#x", a, l, x, y, z, w, h, d, c, t); glTexSubImage3D(a, l, x, y, z, w, h, d, c, t, PTR()); } break;
    case 81: { a = E(texTargets); GLint l = LV(); b = E(ifmts); x = S(); y = S(); w = SZ(); GLint bd = BORDER(); D("glCopyTexImage1D %#x %d %#x %d %d %d %d", a, l, b, x, y, w, bd); glCopyTexImage1D(a, l, b, x, y, w, bd); } break;
    case 82: { a = E(texTargets); GLint l = LV(); b = E(ifmts); x = S(); y = S(); w = SZ(); h = pick(2) ? w : SZ(); GLint bd = BORDER(); D("glCopyTexImage2D %#x %d %#x %d %d %d %d %d", a, l, b, x, y, w, h, bd); glCopyTexImage2D(a, l, b, x, y, w, h, bd); } break;
    case 83: { a = E(texTargets); GLint l = LV(); GLint o = S(); x = S(); y = S(); w = S(); D("glCopyTexSubImage1D %#x %d %d %d %d %d", a, l, o, x, y, w); glCopyTexSubImage1D(a, l, o, x, y, w); } break;
    case 84: { a = E(texTargets); GLint l = LV(); GLint o = S(), p = S(); x = S(); y = S(); w = S(); h = S(); D("glCopyTexSubImage2D %#x %d %d %d %d %d %d %d", a, l, o, p, x, y, w, h); glCopyTexSubImage2D(a, l, o, p, x, y, w, h); } break;
    case 85: { a = E(texTargets); GLint l = LV(); GLint o = S(), p = S(), q = S(); x = S(); y = S(); w = S(); h = S(); D("glCopyTexSubImage3D %#x %d %d %d %d %d %d %d %d", a, l, o, p, q, x, y, w, h); glCopyTexSubImage3D(a, l, o, p, q, x, y, w, h); } break;
    case 86: { a = E(texTargets); GLint l = LV(); c = E(fmts); GLenum t = E(types); D("glGetTexImage %#x %d %#x %#x", a, l, c, t); memset(scratch, 0, 1 << 16); glGetTexImage(a, l, c, t, scratch); unsigned hh = 0; for (int i = 0; i < 1 << 16; i++) hh = hh * 31 + scratch[i]; D(" => %08x", hh); } break;
    case 87: { a = E(texTargets); GLint l = LV(); b = E(ifmts); w = SZ(); h = SZ(); x = I(); D("glCompressedTexImage2D %#x %d %#x %d %d 0 %d", a, l, b, w, h, x); glCompressedTexImage2D(a, l, b, w, h, 0, x, scratch); } break;
    case 88: { x = CNT(); D("glGenTextures %d", x); GLuint n[8] = {0}; glGenTextures(x, x > 0 && x <= 8 ? n : NULL); } break;
    case 89: { a = E(texTargets); GLuint n = NAME(); D("glBindTexture %#x %u", a, n); glBindTexture(a, n); } break;
    case 90: { x = CNT(); D("glDeleteTextures %d", x); glDeleteTextures(x, NAMES(x)); } break;
    case 91: { x = CNT(); D("glPrioritizeTextures %d", x); GLuint *n = NAMES(x); glPrioritizeTextures(x, n, FV(8)); } break;
    case 92: { x = CNT(); D("glAreTexturesResident %d", x); GLuint *n = NAMES(x); GLboolean r[8]; memset(r, 7, 8); GLboolean res = glAreTexturesResident(x, n, r); D(" => %d [", res); for (int i = 0; i < 8; i++) D("%d", r[i]); D("]"); } break;
    case 93: { GLuint n = NAME(); D("glIsTexture %u", n); ret_i(glIsTexture(n)); } break;
    case 94: { x = CNT(); D("glGenLists %d", x); ret_i((long)glGenLists(x)); } break;
    case 95: { x = NAME(); y = CNT(); D("glDeleteLists %d %d", x, y); glDeleteLists(x, y); } break;
    case 96: { GLuint n = NAME(); D("glCallList %u", n); glCallList(n); } break;
    case 97: { x = CNT(); a = E(listTypes); for (int i = 0; i < 64; i++) scratch[i] = (unsigned char)pick(3); D("glCallLists %d %#x", x, a); glCallLists(x, a, (x > 0 || pick(2)) ? scratch : NULL); } break;
    case 98: { x = pick(3) ? pick(3) : I(); D("glListBase %d", x); glListBase(x); } break;
    case 99: { a = E(storePnames); x = S(); D("glPixelStorei %#x %d", a, x); glPixelStorei(a, x); } break;
    case 100: { a = E(storePnames); GLfloat p = F(); if (p > 16) p = 8; D("glPixelStoref %#x %g", a, p); glPixelStoref(a, p); } break;
    case 101: { a = E(transferPnames); GLfloat p = F(); D("glPixelTransferf %#x %g", a, p); glPixelTransferf(a, p); } break;
    case 102: { a = E(transferPnames); x = I(); D("glPixelTransferi %#x %d", a, x); glPixelTransferi(a, x); } break;
    case 103: { a = E(maps); x = SZ(); if (x > 4096) x = 4096; for (int i = 0; i < 4096; i++) ((GLfloat *)scratch)[i] = (GLfloat)(i % 5) * 0.25f; D("glPixelMapfv %#x %d", a, x); glPixelMapfv(a, x, (GLfloat *)scratch); } break;
    case 104: { a = E(maps); x = SZ(); if (x > 4096) x = 4096; for (int i = 0; i < 4096; i++) ((GLuint *)scratch)[i] = (GLuint)i * 0x1010101u; D("glPixelMapuiv %#x %d", a, x); glPixelMapuiv(a, x, (GLuint *)scratch); } break;
    case 105: { a = E(maps); x = SZ(); if (x > 4096) x = 4096; for (int i = 0; i < 4096; i++) ((GLushort *)scratch)[i] = (GLushort)(i * 4099); D("glPixelMapusv %#x %d", a, x); glPixelMapusv(a, x, (GLushort *)scratch); } break;
    case 106: { a = E(maps); static GLfloat v[8192]; SENT(v, 8192); D("glGetPixelMapfv %#x", a); glGetPixelMapfv(a, v); D(" =>"); for (int i = 0; i < 4 && v[i] != -12345.f; i++) D(" %g", v[i]); } break;
    case 107: { GLfloat p = F(), q = F(); D("glPixelZoom %g %g", p, q); glPixelZoom(p, q); } break;
    case 108: { x = S(); y = S(); w = S(); h = S(); c = E(fmts); GLenum t = E(types); D("glReadPixels %d %d %d %d %#x %#x", x, y, w, h, c, t); memset(scratch, 0, 1 << 16); int nul = !pick(8); glReadPixels(x, y, w, h, c, t, nul ? NULL : scratch); if (nul) D(" NULL"); unsigned hh = 0; for (int i = 0; i < 1 << 16; i++) hh = hh * 31 + scratch[i]; D(" => %08x", hh); } break;
    case 109: { w = S(); h = S(); c = E(fmts); GLenum t = E(types); for (int i = 0; i < 1 << 16; i++) scratch[i] = (unsigned char)(i * 7); D("glDrawPixels %d %d %#x %#x", w, h, c, t); glDrawPixels(w, h, c, t, pick(8) ? scratch : NULL); } break;
    case 110: { x = S(); y = S(); w = S(); h = S(); c = E(copyTypes); D("glCopyPixels %d %d %d %d %#x", x, y, w, h, c); glCopyPixels(x, y, w, h, c); } break;
    case 111: { w = S(); h = S(); GLfloat p = F(), q = F(); D("glBitmap %d %d 0 0 %g %g", w, h, p, q); glBitmap(w, h, 0, 0, p, q, scratch); } break;
    case 112: { GLfloat p = F(), q = F(), r = F(); D("glRasterPos3f %g %g %g", p, q, r); glRasterPos3f(p, q, r); } break;
    case 113: { GLfloat p = F(), q = F(); D("glWindowPos2f %g %g", p, q); glWindowPos2f(p, q); } break;
    case 114: { a = E(renderModes); D("glRenderMode %#x", a); ret_i(glRenderMode(a)); } break;
    case 115: { x = SZ(); if (x > 4096) x = 4096; D("glSelectBuffer %d", x); glSelectBuffer(x, selbuf); } break;
    case 116: { x = SZ(); if (x > 4096) x = 4096; a = E(fbTypes); D("glFeedbackBuffer %d %#x", x, a); glFeedbackBuffer(x, a, fbbuf); } break;
    case 117: D("glInitNames"); glInitNames(); break;
    case 118: { x = I(); D("glPushName %d", x); glPushName(x); } break;
    case 119: D("glPopName"); glPopName(); break;
    case 120: { x = I(); D("glLoadName %d", x); glLoadName(x); } break;
    case 121: { GLfloat p = F(); D("glPassThrough %g", p); glPassThrough(p); } break;
    case 122: { x = CNT(); D("glGenBuffers %d", x); GLuint n[8] = {0}; glGenBuffers(x, x > 0 && x <= 8 ? n : NULL); D(" =>"); for (int i = 0; i < 8 && n[i]; i++) D(" %u", n[i]); } break;
    case 123: { a = E(bufTargets); GLuint n = NAME(); D("glBindBuffer %#x %u", a, n); glBindBuffer(a, n); } break;
    case 124: { a = E(bufTargets); GLint s = pick(4) ? 65536 : pick(2) ? -1 : 131072; b = E(bufUsages); D("glBufferData %#x %d %#x", a, s, b); glBufferData(a, s, pick(2) ? scratch : NULL, b); } break;
    case 125: { a = E(bufTargets); GLint o = pick(2) ? S() : 65530, s = S(); D("glBufferSubData %#x %d %d", a, o, s); glBufferSubData(a, o, s, scratch); } break;
    case 126: { a = E(bufTargets); GLint o = pick(2) ? S() : 65530, s = S(); memset(scratch, 0x55, 64); D("glGetBufferSubData %#x %d %d", a, o, s); glGetBufferSubData(a, o, s, scratch); D(" => %02x%02x", scratch[0], scratch[15]); } break;
    case 127: { a = E(bufTargets); b = E(bufAccess); D("glMapBuffer %#x %#x", a, b); void *p = glMapBuffer(a, b); D(" => %s", p ? "ptr" : "NULL"); } break;
    case 128: { a = E(bufTargets); D("glUnmapBuffer %#x", a); ret_i(glUnmapBuffer(a)); } break;
    case 129: { x = CNT(); D("glDeleteBuffers %d", x); glDeleteBuffers(x, NAMES(x)); } break;
    case 130: { a = E(bufTargets); b = E(bufPnames); GLint v = -12345; D("glGetBufferParameteriv %#x %#x", a, b); glGetBufferParameteriv(a, b, &v); D(" => %d", b == GL_BUFFER_MAP_POINTER ? (v != 0) : v); } break;
    case 131: { a = E(bufTargets); b = E(bufPnames); void *p = (void *)1; D("glGetBufferPointerv %#x %#x", a, b); glGetBufferPointerv(a, b, &p); D(" => %s", p == (void *)1 ? "unset" : p ? "ptr" : "NULL"); } break;
    case 132: { GLuint n = NAME(); D("glIsBuffer %u", n); ret_i(glIsBuffer(n)); } break;
    case 133: { x = CNT(); D("glGenQueries %d", x); GLuint n[8] = {0}; glGenQueries(x, x > 0 && x <= 8 ? n : NULL); D(" =>"); for (int i = 0; i < 8 && n[i]; i++) D(" %u", n[i]); } break;
    case 134: { a = E(queryTargets); GLuint n = NAME(); D("glBeginQuery %#x %u", a, n); glBeginQuery(a, n); } break;
    case 135: { a = E(queryTargets); D("glEndQuery %#x", a); glEndQuery(a); } break;
    case 136: { GLuint n = NAME(); b = E(queryPnames); GLint v = -12345; D("glGetQueryObjectiv %u %#x", n, b); glGetQueryObjectiv(n, b, &v); D(" => %d", v); } break;
    case 137: { GLuint n = NAME(); b = E(queryPnames); GLuint v = 12345; D("glGetQueryObjectuiv %u %#x", n, b); glGetQueryObjectuiv(n, b, &v); D(" => %u", v); } break;
    case 138: { a = E(queryTargets); b = E(queryPnames); GLint v = -12345; D("glGetQueryiv %#x %#x", a, b); glGetQueryiv(a, b, &v); D(" => %d", v); } break;
    case 139: { x = CNT(); D("glDeleteQueries %d", x); glDeleteQueries(x, NAMES(x)); } break;
    case 140: { a = E(evalTargets); GLfloat u1 = F(), u2 = pick(4) ? u1 + 1 : F(); x = S(); y = S(); for (int i = 0; i < 4096; i++) ((GLfloat *)scratch)[i] = (GLfloat)(i % 7) * 0.5f; D("glMap1f %#x %g %g %d %d", a, u1, u2, x, y); glMap1f(a, u1, u2, x, y, (GLfloat *)scratch); } break;
    case 141: { a = E(evalTargets); GLfloat u1 = F(), u2 = pick(4) ? u1 + 1 : F(); x = S(); y = S(); GLint vs = pick(2) ? x * y : S(), vo = S(); for (int i = 0; i < 4096; i++) ((GLfloat *)scratch)[i] = (GLfloat)(i % 7) * 0.5f; D("glMap2f %#x %g %g %d %d 0 1 %d %d", a, u1, u2, x, y, vs, vo); glMap2f(a, u1, u2, x, y, 0, 1, vs, vo, (GLfloat *)scratch); } break;
    case 142: { x = S(); GLfloat p = F(), q = F(); D("glMapGrid1f %d %g %g", x, p, q); glMapGrid1f(x, p, q); } break;
    case 143: { x = S(); y = S(); D("glMapGrid2f %d 0 1 %d 0 1", x, y); glMapGrid2f(x, 0, 1, y, 0, 1); } break;
    case 144: { a = E(polyModes); x = S(); y = S(); D("glEvalMesh1 %#x %d %d", a, x, y); glEvalMesh1(a, x, y); } break;
    case 145: { a = E(polyModes); x = S(); y = S(); D("glEvalMesh2 %#x %d %d 0 2", a, x, y); glEvalMesh2(a, x, y, 0, 2); } break;
    case 146: { static const GLenum q[] = {GL_COEFF, GL_ORDER, GL_DOMAIN, GL_DOMAIN + 1, 0}; a = E(evalTargets); b = E(q); static GLfloat v[8192]; SENT(v, 8192); D("glGetMapfv %#x %#x", a, b); glGetMapfv(a, b, v); D(" =>"); for (int i = 0; i < 4 && v[i] != -12345.f; i++) D(" %g", v[i]); } break;
    case 147: { static const GLint sz[] = {2, 3, 4, 1, 5, 0}; x = PICK(sz); a = E(arrTypes); y = S(); D("glVertexPointer %d %#x %d", x, a, y); glVertexPointer(x, a, y, APTR()); } break;
    case 148: { static const GLint sz[] = {3, 4, 1, 2, 5, 0}; x = PICK(sz); a = E(arrTypes); y = S(); D("glColorPointer %d %#x %d", x, a, y); glColorPointer(x, a, y, APTR()); } break;
    case 149: { a = E(arrTypes); y = S(); D("glNormalPointer %#x %d", a, y); glNormalPointer(a, y, APTR()); } break;
    case 150: { static const GLint sz[] = {1, 2, 3, 4, 5, 0}; x = PICK(sz); a = E(arrTypes); y = S(); D("glTexCoordPointer %d %#x %d", x, a, y); glTexCoordPointer(x, a, y, APTR()); } break;
    case 151: { a = E(arrTypes); y = S(); D("glIndexPointer %#x %d", a, y); glIndexPointer(a, y, APTR()); } break;
    case 152: { y = S(); D("glEdgeFlagPointer %d", y); glEdgeFlagPointer(y, APTR()); } break;
    case 153: { a = E(arrTypes); y = S(); D("glFogCoordPointer %#x %d", a, y); glFogCoordPointer(a, y, APTR()); } break;
    case 154: { static const GLint sz[] = {3, 4, 2}; x = PICK(sz); a = E(arrTypes); y = S(); D("glSecondaryColorPointer %d %#x %d", x, a, y); glSecondaryColorPointer(x, a, y, APTR()); } break;
    case 155: { a = E(ilFormats); y = S(); D("glInterleavedArrays %#x %d", a, y); glInterleavedArrays(a, y, APTR()); } break;
    case 156: { a = E(modes); x = pick(2) ? 0 : S(); y = CNT(); D("glDrawArrays %#x %d %d", a, x, y); glDrawArrays(a, x, y); } break;
    case 157: { a = E(modes); y = CNT(); static const GLenum it[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_BYTE, GL_INT, GL_FLOAT}; b = E(it); memset(scratch + 4096, 0, 64); D("glDrawElements %#x %d %#x", a, y, b); GLint eb = 0; glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &eb); glGetError(); glDrawElements(a, y, b, eb ? (const void *)(intptr_t)(pick(2) * 8) : (const void *)(scratch + 4096)); } break;
    case 158: { a = E(modes); x = S(); GLint e2 = S(); y = CNT(); memset(scratch + 4096, 0, 64); D("glDrawRangeElements %#x %d %d %d", a, x, e2, y); GLint eb = 0; glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &eb); glGetError(); glDrawRangeElements(a, x, e2, y, GL_UNSIGNED_SHORT, eb ? (const void *)8 : (const void *)(scratch + 4096)); } break;
    case 159: { a = E(modes); GLint f[3] = {0, 1, S()}, cn[3] = {CNT(), CNT(), CNT()}; x = CNT(); D("glMultiDrawArrays %#x {%d %d %d} %d", a, cn[0], cn[1], cn[2], x); glMultiDrawArrays(a, f, cn, x > 3 ? 3 : x); } break;
    case 160: { x = S(); D("glArrayElement %d", x); glArrayElement(x); } break;
    case 161: { a = GL_CLIP_PLANE0 + pick(10) - 1; D("glClipPlane %#x", a); GLdouble eq[4] = {F(), F(), F(), F()}; D(" {%g %g %g %g}", eq[0], eq[1], eq[2], eq[3]); glClipPlane(a, eq); } break;
    case 162: { a = GL_CLIP_PLANE0 + pick(10) - 1; GLdouble eq[4] = {-9, -9, -9, -9}; D("glGetClipPlane %#x", a); glGetClipPlane(a, eq); D(" => %g %g %g %g", eq[0], eq[1], eq[2], eq[3]); } break;
    case 163: { for (int i = 0; i < 128; i++) scratch[i] = (unsigned char)(i * 37 + 1); D("glPolygonStipple"); glPolygonStipple(scratch); } break;
    case 164: { a = E(accumOps); GLfloat p = F(); D("glAccum %#x %g", a, p); glAccum(a, p); } break;
    case 165: { a = E(bufs); D("glDrawBuffer %#x", a); glDrawBuffer(a); } break;
    case 166: { a = E(bufs); D("glReadBuffer %#x", a); glReadBuffer(a); } break;
    case 167: { x = I(); D("glIndexMask %d", x); glIndexMask(x); } break;
    case 168: { a = E(strings); D("glGetString %#x", a); D(" => %s", glGetString(a) ? "str" : "NULL"); } break;
    case 169: { GLfloat p = F(), q = F(), r = F(), s = F(); D("glRectf %g %g %g %g", p, q, r, s); glRectf(p, q, r, s); } break;
    case 170: D("glFlush"); glFlush(); break;
    case 171: D("glFinish"); glFinish(); break;
    case 172: { GLfloat p = F(); x = pick(2); D("glSampleCoverage %g %d", p, x); glSampleCoverage(p, x); } break;
    case 173: { a = E(texTargets); x = LV(); b = pick(4) ? lvlPnames[pick(L(lvlPnames))] : E(texPnames); GLint v = -12345; D("glGetTexLevelParameteriv %#x %d %#x", a, x, b); glGetTexLevelParameteriv(a, x, b, &v); D(" => %d", v); } break;
    case 174: { a = E(texTargets); b = E(texPnames); GLfloat v[8]; SENT(v, 8); D("glGetTexParameterfv %#x %#x", a, b); glGetTexParameterfv(a, b, v); D(" =>"); for (int i = 0; i < 8 && v[i] != -12345.f; i++) D(" %g", v[i]); } break;
    case 175: { a = E(texenvTargets); b = E(texenvPnames); GLint v[8]; for (int i = 0; i < 8; i++) v[i] = -12345; D("glGetTexEnviv %#x %#x", a, b); glGetTexEnviv(a, b, v); D(" =>"); for (int i = 0; i < 8 && v[i] != -12345; i++) D(" %d", v[i]); } break;
    case 176: { a = E(coords); b = E(genPnames); GLint v[8]; for (int i = 0; i < 8; i++) v[i] = -12345; D("glGetTexGeniv %#x %#x", a, b); glGetTexGeniv(a, b, v); D(" =>"); for (int i = 0; i < 8 && v[i] != -12345; i++) D(" %d", v[i]); } break;
    case 177: { a = pick(3) ? names[pick(NNAMES)].e : E(caps); GLint v[20]; for (int i = 0; i < 20; i++) v[i] = -12345; D("glGetIntegerv %#x", a); glGetIntegerv(a, v); D(" =>"); for (int i = 0; i < 20 && v[i] != -12345; i++) D(" %d", v[i]); } break;
    case 178: { a = E(ptrPnames); void *p = (void *)1; D("glGetPointerv %#x", a); glGetPointerv(a, &p); D(" => %s", p == (void *)1 ? "unset" : ptrval(p)); } break;
    case 179: { x = NAME(); a = E(listModes); D("glNewList(raw) %d %#x", x, a); glNewList(x, a); } break;
    case 180: D("glEndList(raw)"); glEndList(); break;
    case 181: { GLfloat p = F(), q = F(), r = F(), s = F(); D("glColor4f %g %g %g %g", p, q, r, s); glColor4f(p, q, r, s); } break;
    case 182: { GLfloat p = F(), q = F(), r = F(); D("glNormal3f %g %g %g", p, q, r); glNormal3f(p, q, r); } break;
    case 183: { a = E(units); GLfloat p = F(), q = F(); D("glMultiTexCoord2f %#x %g %g", a, p, q); glMultiTexCoord2f(a, p, q); } break;
    case 184: { GLfloat p = F(); D("glIndexf %g", p); glIndexf(p); } break;
    case 185: { x = I(); D("glEdgeFlag %d", x); glEdgeFlag(x); } break;
    case 186: { GLfloat p = F(); D("glFogCoordf %g", p); glFogCoordf(p); } break;
    case 187: { GLfloat p = F(), q = F(), r = F(); D("glSecondaryColor3f %g %g %g", p, q, r); glSecondaryColor3f(p, q, r); } break;
    case 188: { a = E(texTargets); b = E(ifmts); w = S(); c = E(fmts); GLenum t = E(types); D("glColorTable %#x %#x %d %#x %#x", a, b, w, c, t); glColorTable(a, b, w, c, t, scratch); } break;
    case 189: { a = E(caps); b = E(ifmts); w = S(); x = pick(2); D("glHistogram %#x %d %#x %d", a, w, b, x); glHistogram(a, w, b, x); } break;
    case 190: { a = E(caps); D("glResetMinmax %#x", a); glResetMinmax(a); } break;
    case 191: { a = E(caps); b = E(ifmts); w = S(); h = S(); c = E(fmts); GLenum t = E(types); D("glConvolutionFilter2D %#x %#x %d %d %#x %#x", a, b, w, h, c, t); glConvolutionFilter2D(a, b, w, h, c, t, scratch); } break;
    case 192: { a = E(lightPnames); D("glLightModelfv %#x", a); glLightModelfv(a, FV(4)); } break;
    case 193: { GLfloat p = F(), q = F(); D("glEvalCoord2f %g %g", p, q); glEvalCoord2f(p, q); } break;
    case 194: { x = S(); D("glEvalPoint1 %d", x); glEvalPoint1(x); } break;
    case 195: { GLfloat p = F(), q = F(), r = F(); D("glVertex3f %g %g %g", p, q, r); glVertex3f(p, q, r); } break;
    case 196: { a = E(texTargets); b = E(texPnames); D("glTexParameteriv %#x %#x", a, b); GLint *v = IV(4); v[0] = pick(2) ? (GLint)E(texVals) : v[0]; glTexParameteriv(a, b, v); } break;
    case 197: { a = E(faces); b = E(lightPnames); D("glMateriali %#x %#x", a, b); glMateriali(a, b, I()); } break;
    case 198: { GLint v[4] = {I(), I(), I(), I()}; D("glColor4iv %d %d %d %d", v[0], v[1], v[2], v[3]); glColor4iv(v); } break;
    case 199: { GLdouble p = F(), q = F(), r = F(), s = F(); D("glRasterPos4d %g %g %g %g", p, q, r, s); glRasterPos4d(p, q, r, s); } break;
    default: return 0;
    }
    return 1;
}
/* ---- the driver ---- */
static long ncall;
static void drain(void)
{
    GLenum e;
    int n = 0;
    printf("%ld %s ->", ncall, desc);
    while ((e = glGetError()) != GL_NO_ERROR && n < 10) { printf(" %#x", e); n++; }
    printf(n ? "\n" : " ok\n");
    snapshot();
}
static void one(void)
{
    dlen = 0;
    desc[0] = 0;
    while (!op(pick(NOPS))) {}
    ncall++;
    drain();
}
/* calls inside glBegin/glEnd: the errors show after glEnd */
static const int inbegin_ops[] = {181, 182, 183, 184, 185, 186, 187, 193, 194, 195, 195, 195, 160, 62, 63, 96, 97, 199, 198};
static void begin_block(void)
{
    GLenum m = pick(6) ? modes[pick(10)] : E(modes);
    dlen = 0;
    D("glBegin %#x;", m);
    glBegin(m);
    int n = 1 + pick(5);
    for (int i = 0; i < n; i++) {
        if (pick(3)) op(PICK(inbegin_ops));
        else while (!op(pick(NOPS))) {}
        D(";");
    }
    if (!pick(10)) {
        GLenum e = glGetError();
        D(" glGetError inside => %#x;", e);
    }
    D(" glEnd");
    glEnd();
    ncall++;
    drain();
}
static void list_block(void)
{
    GLuint n = NAME();
    GLenum m = pick(8) ? listModes[pick(2)] : E(listModes);
    dlen = 0;
    D("glNewList %u %#x", n, m);
    glNewList(n, m);
    ncall++;
    drain();
    int k = 1 + pick(6);
    for (int i = 0; i < k; i++) {
        if (pick(6) || !getenv("LISTBEGIN")) one();
        else begin_block();
    }
    dlen = 0;
    D("glEndList");
    glEndList();
    ncall++;
    drain();
}
int main(int argc, char **argv)
{
    unsigned seed = argc > 1 ? (unsigned)atoi(argv[1]) : 1;
    long calls = argc > 2 ? atol(argv[2]) : 3000;
    setvbuf(stdout, NULL, _IOLBF, 0);
    rng = seed * 2654435761u + 12345;
    if (!rng) rng = 1;
    for (int i = 0; i < 20; i++) nx();
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    static unsigned char fb[32 * 32 * 4];
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, 32, 32)) { printf("no context\n"); return 1; }
    for (size_t i = 0; i < sizeof scratch; i++) scratch[i] = (unsigned char)(i * 13 + 5);
    /* no array pointer is ever NULL (a draw through one would crash) */
    glVertexPointer(4, GL_FLOAT, 0, scratch);
    glNormalPointer(GL_FLOAT, 0, scratch);
    glColorPointer(4, GL_FLOAT, 0, scratch);
    glIndexPointer(GL_FLOAT, 0, scratch);
    glEdgeFlagPointer(0, scratch);
    glFogCoordPointer(GL_FLOAT, 0, scratch);
    glSecondaryColorPointer(3, GL_FLOAT, 0, scratch);
    for (int u = 0; u < 8; u++) {
        glClientActiveTexture(GL_TEXTURE0 + u);
        glTexCoordPointer(4, GL_FLOAT, 0, scratch);
    }
    glClientActiveTexture(GL_TEXTURE0);
    glGetError();
    dlen = 0;
    D("start");
    drain();
    while (ncall < calls) {
        int r = pick(40);
        if (r < 3) begin_block();
        else if (r < 5) list_block();
        else one();
    }
    printf("done %ld calls\n", ncall);
    return 0;
}
