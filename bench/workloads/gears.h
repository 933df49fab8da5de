/* gears.h - the gears workloads: three glxgears-style lit, flat-shaded
 * gears (c-examples/gear.h: 20 + 10 + 10 teeth, 960 triangles), each turned
 * by the frame index, in a perspective view with depth test and back-face
 * culling, one directional light with specular.
 *
 * GEARS_LISTS 0: every frame issues the gears' glBegin/glNormal/glVertex/
 * glEnd calls (immediate mode; the calls are recorded once in setup so the
 * C side computes no trigonometry per frame).  GEARS_LISTS 1: the gears are
 * compiled into three display lists in setup and every frame calls them.
 */
#include "bench.h"

/* Record the calls gear.h makes, to replay them as immediate mode. */
enum { REC_BEGIN, REC_END, REC_NORMAL, REC_VERTEX };
typedef struct {
    int op;
    GLfloat v[3];
} Rec;
static Rec *rec[3];
static int rec_n[3], rec_cap[3], rec_gear;

static void rec_push(int op, GLfloat x, GLfloat y, GLfloat z)
{
    int g = rec_gear;
    if (rec_n[g] == rec_cap[g]) {
        rec_cap[g] = rec_cap[g] ? 2 * rec_cap[g] : 1024;
        Rec *p = realloc(rec[g], sizeof(Rec) * (size_t)rec_cap[g]);
        if (!p)
            exit(3);
        rec[g] = p;
    }
    rec[g][rec_n[g]++] = (Rec){op, {x, y, z}};
}
static void rec_begin(GLenum m) { rec_push(REC_BEGIN, (GLfloat)m, 0, 0); }
static void rec_end(void) { rec_push(REC_END, 0, 0, 0); }
static void rec_normal(GLfloat x, GLfloat y, GLfloat z) { rec_push(REC_NORMAL, x, y, z); }
static void rec_vertex(GLfloat x, GLfloat y, GLfloat z) { rec_push(REC_VERTEX, x, y, z); }

#define glBegin rec_begin
#define glEnd rec_end
#define glNormal3f rec_normal
#define glVertex3f rec_vertex
#include "../../c-examples/gear.h"
#undef glBegin
#undef glEnd
#undef glNormal3f
#undef glVertex3f

static void replay(int g)
{
    for (const Rec *r = rec[g], *e = rec[g] + rec_n[g]; r < e; r++) {
        switch (r->op) {
        case REC_BEGIN:
            glBegin((GLenum)r->v[0]);
            break;
        case REC_END:
            glEnd();
            break;
        case REC_NORMAL:
            glNormal3fv(r->v);
            break;
        default:
            glVertex3fv(r->v);
        }
    }
}

static GLuint lists;
static const GLfloat gear_color[3][4] = {
    {0.8f, 0.1f, 0.0f, 1.0f}, {0.0f, 0.8f, 0.2f, 1.0f}, {0.2f, 0.2f, 1.0f, 1.0f}};

static void setup(int w, int h)
{
    rec_gear = 0;
    gear(1.0, 4.0, 1.0, 20, 0.7);
    rec_gear = 1;
    gear(0.5, 2.0, 2.0, 10, 0.7);
    rec_gear = 2;
    gear(1.3, 2.0, 0.5, 10, 0.7);

    static const GLfloat pos[4] = {5.0f, 5.0f, 10.0f, 0.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double a = (double)h / (double)w;
    glFrustum(-1.0, 1.0, -a, a, 5.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_FLAT);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    if (GEARS_LISTS) {
        lists = glGenLists(3);
        for (int g = 0; g < 3; g++) {
            glNewList(lists + (GLuint)g, GL_COMPILE);
            glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gear_color[g]);
            replay(g);
            glEndList();
        }
    }
}

static void draw_gear(int g)
{
    if (GEARS_LISTS) {
        glCallList(lists + (GLuint)g);
    } else {
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gear_color[g]);
        replay(g);
    }
}

static void frame(int i, int w, int h)
{
    (void)w;
    (void)h;
    float angle = 2.0f * (float)i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -40.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glPushMatrix();
    glTranslatef(-3.0f, -2.0f, 0.0f);
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    draw_gear(0);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(3.1f, -2.0f, 0.0f);
    glRotatef(-2.0f * angle - 9.0f, 0.0f, 0.0f, 1.0f);
    draw_gear(1);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-3.1f, 4.2f, 0.0f);
    glRotatef(-2.0f * angle - 25.0f, 0.0f, 0.0f, 1.0f);
    draw_gear(2);
    glPopMatrix();
}

int main(int argc, char **argv) { return bench_main(argc, argv); }
