/* check.h - tiny check helpers for softgl's C-level tests.
 *
 * Every check prints one line, "ok <what>" or "FAIL <what>: ...", and
 * counts; check_summary() prints "checks: N failed: M" and returns the exit
 * status (0 only when nothing failed). harness/tests/c_errors.rs runs the
 * programs and asserts on those lines. */
#ifndef SOFTGL_CHECK_H
#define SOFTGL_CHECK_H

#include <GL/gl.h>
#include <stdio.h>

static int checks_run, checks_failed;

static inline const char *err_name(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "(not a GL error code)";
    }
}

static inline int valid_error_code(GLenum e)
{
    return e == GL_NO_ERROR || (e >= GL_INVALID_ENUM && e <= GL_OUT_OF_MEMORY);
}

/* A boolean check. */
#define CHECK(cond, what)                                                     \
    do {                                                                      \
        checks_run++;                                                         \
        if (cond) {                                                           \
            printf("ok %s\n", what);                                          \
        } else {                                                              \
            checks_failed++;                                                  \
            printf("FAIL %s (line %d): %s is false\n", what, __LINE__, #cond); \
        }                                                                     \
    } while (0)

/* glGetError() must return `want`, and then GL_NO_ERROR (the flag is
 * cleared by reading it, GL 1.5 §2.5). */
#define EXPECT_ERR(want, what)                                                \
    do {                                                                      \
        GLenum got_ = glGetError();                                           \
        GLenum then_ = glGetError();                                          \
        checks_run++;                                                         \
        if (got_ == (GLenum)(want) && then_ == GL_NO_ERROR) {                 \
            printf("ok %s\n", what);                                          \
        } else {                                                              \
            checks_failed++;                                                  \
            printf("FAIL %s (line %d): glGetError = %s (0x%04x) then %s, "    \
                   "want %s\n",                                               \
                   what, __LINE__, err_name(got_), got_, err_name(then_),     \
                   err_name(want));                                           \
        }                                                                     \
    } while (0)

static inline int check_summary(void)
{
    printf("checks: %d failed: %d\n", checks_run, checks_failed);
    return checks_failed ? 1 : 0;
}

#endif
