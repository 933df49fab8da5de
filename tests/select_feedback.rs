//! Selection and feedback (GL 1.5 §5.2, §5.3) through the Rust API: every
//! error of glRenderMode, glSelectBuffer, the name stack commands,
//! glFeedbackBuffer and glPassThrough (their reference pages), that an
//! erroring call changes nothing, the hit records and feedback values, and
//! that nothing is rasterized in either mode.

mod common;

use common::ctx;
use softgl::gl::*;
use softgl::*;

fn geti(gl: &Context, pname: u32) -> i32 {
    gl.get_integers(pname).unwrap()[0]
}

/// The queryable selection/feedback state, to check erroring calls.
fn mode_state(gl: &Context) -> Vec<i32> {
    [
        GL_RENDER_MODE,
        GL_NAME_STACK_DEPTH,
        GL_SELECTION_BUFFER_SIZE,
        GL_FEEDBACK_BUFFER_SIZE,
        GL_FEEDBACK_BUFFER_TYPE,
    ]
    .iter()
    .map(|&p| geti(gl, p))
    .collect()
}

fn point(gl: &mut Context, z: f32) {
    gl.begin(Primitive::Points).unwrap();
    gl.vertex(0.0, 0.0, z, 1.0);
    gl.end().unwrap();
}

fn select_values(r: RenderModeResult) -> (i32, Vec<u32>) {
    match r.values {
        ModeValues::Select { values, .. } => (r.count, values),
        v => panic!("not selection values: {v:?}"),
    }
}

fn feedback_values(r: RenderModeResult) -> (i32, Vec<f32>) {
    match r.values {
        ModeValues::Feedback { values, .. } => (r.count, values),
        v => panic!("not feedback values: {v:?}"),
    }
}

#[test]
fn enums_decode_exactly_the_spec_values() {
    for m in [GL_RENDER, GL_SELECT, GL_FEEDBACK] {
        assert_eq!(RenderMode::try_from(m).unwrap().gl(), m);
    }
    for t in [
        GL_2D,
        GL_3D,
        GL_3D_COLOR,
        GL_3D_COLOR_TEXTURE,
        GL_4D_COLOR_TEXTURE,
    ] {
        assert_eq!(FeedbackType::try_from(t).unwrap().gl(), t);
    }
    for bad in [0, GL_RENDER + 3, GL_RGB, GL_4D_COLOR_TEXTURE + 1] {
        assert_eq!(RenderMode::try_from(bad), Err(Error::InvalidEnum));
        assert_eq!(FeedbackType::try_from(bad), Err(Error::InvalidEnum));
    }
}

#[test]
fn initial_state() {
    let gl = ctx(16, 16);
    assert_eq!(
        mode_state(&gl),
        vec![GL_RENDER as i32, 0, 0, 0, GL_2D as i32]
    );
    assert_eq!(geti(&gl, GL_MAX_NAME_STACK_DEPTH), 64);
    assert_eq!(gl.render_mode_pointer(GL_SELECTION_BUFFER_POINTER), Some(0));
    assert_eq!(gl.render_mode_pointer(GL_FEEDBACK_BUFFER_POINTER), Some(0));
    assert_eq!(gl.render_mode_pointer(GL_VERTEX_ARRAY_POINTER), None);
}

#[test]
fn render_mode_errors() {
    let mut gl = ctx(16, 16);
    let before = mode_state(&gl);
    // Before glSelectBuffer / glFeedbackBuffer.
    assert_eq!(
        gl.render_mode(RenderMode::Select),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.render_mode(RenderMode::Feedback),
        Err(Error::InvalidOperation)
    );
    assert_eq!(mode_state(&gl), before);
    gl.select_buffer(8, 1).unwrap();
    gl.feedback_buffer(8, FeedbackType::D3, 2).unwrap();
    // Inside glBegin/glEnd.
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.render_mode(RenderMode::Select),
        Err(Error::InvalidOperation)
    );
    gl.end().unwrap();
    assert_eq!(gl.current_render_mode(), RenderMode::Render);
    // A size-0 buffer is a call of glSelectBuffer (§5.2).
    gl.select_buffer(0, 0).unwrap();
    assert_eq!(gl.render_mode(RenderMode::Select).unwrap().count, 0);
    assert_eq!(geti(&gl, GL_RENDER_MODE), GL_SELECT as i32);
}

#[test]
fn select_buffer_errors() {
    let mut gl = ctx(16, 16);
    assert_eq!(gl.select_buffer(-1, 1), Err(Error::InvalidValue));
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.select_buffer(4, 1), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_eq!(geti(&gl, GL_SELECTION_BUFFER_SIZE), 0);
    gl.select_buffer(4, 0x1000).unwrap();
    assert_eq!(geti(&gl, GL_SELECTION_BUFFER_SIZE), 4);
    assert_eq!(
        gl.render_mode_pointer(GL_SELECTION_BUFFER_POINTER),
        Some(0x1000)
    );
    gl.render_mode(RenderMode::Select).unwrap();
    let before = mode_state(&gl);
    assert_eq!(gl.select_buffer(8, 0x2000), Err(Error::InvalidOperation));
    assert_eq!(mode_state(&gl), before);
    assert_eq!(
        gl.render_mode_pointer(GL_SELECTION_BUFFER_POINTER),
        Some(0x1000)
    );
}

#[test]
fn feedback_buffer_errors() {
    let mut gl = ctx(16, 16);
    assert_eq!(
        gl.feedback_buffer(-1, FeedbackType::D2, 1),
        Err(Error::InvalidValue)
    );
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.feedback_buffer(4, FeedbackType::D3, 1),
        Err(Error::InvalidOperation)
    );
    gl.end().unwrap();
    assert_eq!(geti(&gl, GL_FEEDBACK_BUFFER_SIZE), 0);
    gl.feedback_buffer(4, FeedbackType::D3ColorTexture, 0x10)
        .unwrap();
    assert_eq!(
        geti(&gl, GL_FEEDBACK_BUFFER_TYPE),
        GL_3D_COLOR_TEXTURE as i32
    );
    gl.render_mode(RenderMode::Feedback).unwrap();
    let before = mode_state(&gl);
    assert_eq!(
        gl.feedback_buffer(8, FeedbackType::D2, 0x20),
        Err(Error::InvalidOperation)
    );
    assert_eq!(mode_state(&gl), before);
    assert_eq!(
        gl.render_mode_pointer(GL_FEEDBACK_BUFFER_POINTER),
        Some(0x10)
    );
}

#[test]
fn name_stack_errors_and_ignored_outside_selection() {
    let mut gl = ctx(16, 16);
    // GL_RENDER: ignored, no error.
    gl.push_name(1).unwrap();
    gl.load_name(2).unwrap();
    gl.pop_name().unwrap();
    gl.pop_name().unwrap();
    gl.init_names().unwrap();
    assert_eq!(geti(&gl, GL_NAME_STACK_DEPTH), 0);
    gl.select_buffer(64, 1).unwrap();
    gl.render_mode(RenderMode::Select).unwrap();
    assert_eq!(gl.load_name(3), Err(Error::InvalidOperation));
    assert_eq!(gl.pop_name(), Err(Error::StackUnderflow));
    for i in 0..MAX_NAME_STACK_DEPTH as u32 {
        gl.push_name(i).unwrap();
    }
    assert_eq!(gl.push_name(99), Err(Error::StackOverflow));
    assert_eq!(geti(&gl, GL_NAME_STACK_DEPTH), 64);
    assert_eq!(gl.name_stack().last(), Some(&63));
    gl.init_names().unwrap();
    gl.push_name(5).unwrap();
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.push_name(1), Err(Error::InvalidOperation));
    assert_eq!(gl.pop_name(), Err(Error::InvalidOperation));
    assert_eq!(gl.load_name(1), Err(Error::InvalidOperation));
    assert_eq!(gl.init_names(), Err(Error::InvalidOperation));
    assert_eq!(gl.pass_through(1.0), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_eq!(gl.name_stack(), &[5]);
    gl.load_name(6).unwrap();
    assert_eq!(gl.name_stack(), &[6]);
    // glRenderMode clears the stack.
    gl.render_mode(RenderMode::Render).unwrap();
    assert_eq!(geti(&gl, GL_NAME_STACK_DEPTH), 0);
}

#[test]
fn hit_records() {
    let mut gl = ctx(32, 32);
    gl.select_buffer(64, 1).unwrap();
    gl.render_mode(RenderMode::Select).unwrap();
    point(&mut gl, 0.5); // empty stack
    gl.push_name(3).unwrap();
    point(&mut gl, -0.5);
    point(&mut gl, 1.0);
    gl.push_name(4).unwrap();
    point(&mut gl, 2.0); // outside the clip volume: no hit
    gl.load_name(5).unwrap();
    // A triangle through the near plane: the hit has the clipped z range.
    gl.begin(Primitive::Triangles).unwrap();
    gl.vertex(-0.5, -0.5, -3.0, 1.0);
    gl.vertex(0.5, -0.5, 0.0, 1.0);
    gl.vertex(0.0, 0.5, 0.0, 1.0);
    gl.end().unwrap();
    gl.enable(Cap::CullFace).unwrap();
    gl.load_name(6).unwrap();
    gl.begin(Primitive::Triangles).unwrap(); // clockwise: culled
    gl.vertex(-0.5, -0.5, 0.0, 1.0);
    gl.vertex(0.0, 0.5, 0.0, 1.0);
    gl.vertex(0.5, -0.5, 0.0, 1.0);
    gl.end().unwrap();
    gl.load_name(7).unwrap();
    gl.rect(-0.5, -0.5, 0.5, 0.5).unwrap();
    let (n, v) = select_values(gl.render_mode(RenderMode::Render).unwrap());
    let half = 2147483648; // round(0.5 · (2³² − 1))
    assert_eq!(n, 4);
    assert_eq!(
        v,
        vec![
            0,
            3221225471,
            3221225471, // round(0.75 · (2³² − 1))
            1,
            1073741824,
            u32::MAX,
            3, //
            2,
            0,
            half,
            3,
            5, //
            2,
            half,
            half,
            3,
            7,
        ]
    );
}

#[test]
fn selection_overflow() {
    let mut gl = ctx(16, 16);
    gl.select_buffer(5, 1).unwrap();
    gl.render_mode(RenderMode::Select).unwrap();
    gl.push_name(1).unwrap();
    point(&mut gl, 0.0);
    gl.push_name(2).unwrap();
    point(&mut gl, 0.0);
    let (n, v) = select_values(gl.render_mode(RenderMode::Select).unwrap());
    assert_eq!((n, v), (-1, vec![1, 2147483648, 2147483648, 1, 2]));
    // The next session starts afresh.
    let (n, v) = select_values(gl.render_mode(RenderMode::Render).unwrap());
    assert_eq!((n, v.len()), (0, 0));
}

#[test]
fn feedback_tokens_and_vertices() {
    let mut gl = ctx(64, 48);
    gl.feedback_buffer(1000, FeedbackType::D4ColorTexture, 1)
        .unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    gl.pass_through(7.5).unwrap();
    gl.color(2.0, 0.5, -1.0, 1.0); // clamped
    gl.tex_coord(0.25, 0.5, 0.0, 2.0);
    point(&mut gl, 0.5);
    gl.begin(Primitive::LineStrip).unwrap();
    gl.vertex(-0.5, -0.5, 0.0, 1.0);
    gl.vertex(0.5, -0.5, 0.0, 1.0);
    gl.vertex(0.5, 0.5, 0.0, 2.0);
    gl.end().unwrap();
    let (n, v) = feedback_values(gl.render_mode(RenderMode::Render).unwrap());
    let attrs = [1.0, 0.5, 0.0, 1.0, 0.25, 0.5, 0.0, 2.0];
    let mut want = vec![GL_PASS_THROUGH_TOKEN as f32, 7.5, GL_POINT_TOKEN as f32];
    want.extend([32.0, 24.0, 0.75, 1.0]);
    want.extend(attrs);
    let line = |want: &mut Vec<f32>, a: [f32; 4], b: [f32; 4]| {
        want.push(GL_LINE_TOKEN as f32);
        want.extend(a);
        want.extend(attrs);
        want.extend(b);
        want.extend(attrs);
    };
    line(&mut want, [16.0, 12.0, 0.5, 1.0], [48.0, 12.0, 0.5, 1.0]);
    line(&mut want, [48.0, 12.0, 0.5, 1.0], [40.0, 30.0, 0.5, 2.0]);
    assert_eq!(v, want);
    assert_eq!(n as usize, want.len());
}

#[test]
fn feedback_of_clipped_and_culled_polygons() {
    let mut gl = ctx(64, 48);
    gl.feedback_buffer(1000, FeedbackType::D2, 1).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    gl.enable(Cap::CullFace).unwrap();
    // A quad half outside on the left: the part inside, as triangles.
    gl.begin(Primitive::Quads).unwrap();
    gl.vertex(-2.0, -0.5, 0.0, 1.0);
    gl.vertex(0.5, -0.5, 0.0, 1.0);
    gl.vertex(0.5, 0.5, 0.0, 1.0);
    gl.vertex(-2.0, 0.5, 0.0, 1.0);
    gl.end().unwrap();
    gl.pass_through(1.0).unwrap();
    // Clockwise: culled, nothing fed back.
    gl.begin(Primitive::Triangles).unwrap();
    gl.vertex(-0.5, -0.5, 0.0, 1.0);
    gl.vertex(0.0, 0.5, 0.0, 1.0);
    gl.vertex(0.5, -0.5, 0.0, 1.0);
    gl.end().unwrap();
    let (_, v) = feedback_values(gl.render_mode(RenderMode::Render).unwrap());
    let pt = GL_PASS_THROUGH_TOKEN as f32;
    let end = v
        .iter()
        .position(|&x| x == pt)
        .expect("the pass-through marker");
    assert_eq!(&v[end..], &[pt, 1.0], "the culled triangle is not fed back");
    // Every polygon is a triangle inside the window, covering x ∈ [0, 48].
    let mut i = 0;
    let mut xs = Vec::new();
    while i < end {
        assert_eq!(v[i], GL_POLYGON_TOKEN as f32);
        assert_eq!(v[i + 1], 3.0);
        for k in 0..3 {
            let (x, y) = (v[i + 2 + 2 * k], v[i + 3 + 2 * k]);
            assert!(
                (0.0..=48.0).contains(&x) && (12.0..=36.0).contains(&y),
                "({x}, {y})"
            );
            xs.push(x);
        }
        i += 8;
    }
    assert!(xs.contains(&0.0) && xs.contains(&48.0));
}

#[test]
fn feedback_overflow_and_types() {
    let mut gl = ctx(16, 16);
    gl.feedback_buffer(3, FeedbackType::D2, 1).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    gl.pass_through(1.0).unwrap();
    gl.pass_through(2.0).unwrap();
    let (n, v) = feedback_values(gl.render_mode(RenderMode::Feedback).unwrap());
    assert_eq!(
        (n, v),
        (
            -1,
            vec![
                GL_PASS_THROUGH_TOKEN as f32,
                1.0,
                GL_PASS_THROUGH_TOKEN as f32
            ]
        )
    );
    // Exactly full is no overflow.
    gl.render_mode(RenderMode::Render).unwrap();
    gl.feedback_buffer(3, FeedbackType::D2, 1).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    point(&mut gl, 0.0);
    let (n, _) = feedback_values(gl.render_mode(RenderMode::Render).unwrap());
    assert_eq!(n, 3);
    // Values per vertex of each type (table 5.2).
    for (ty, per) in [
        (FeedbackType::D2, 2),
        (FeedbackType::D3, 3),
        (FeedbackType::D3Color, 7),
        (FeedbackType::D3ColorTexture, 11),
        (FeedbackType::D4ColorTexture, 12),
    ] {
        gl.feedback_buffer(100, ty, 1).unwrap();
        gl.render_mode(RenderMode::Feedback).unwrap();
        point(&mut gl, 0.0);
        let (n, _) = feedback_values(gl.render_mode(RenderMode::Render).unwrap());
        assert_eq!(n, 1 + per, "{ty:?}");
    }
    // glPassThrough outside feedback mode does nothing.
    gl.select_buffer(4, 1).unwrap();
    gl.render_mode(RenderMode::Select).unwrap();
    gl.pass_through(3.0).unwrap();
    assert_eq!(gl.render_mode(RenderMode::Render).unwrap().count, 0);
}

#[test]
fn nothing_is_rasterized_in_select_or_feedback_mode() {
    let mut gl = ctx(16, 16);
    gl.select_buffer(16, 1).unwrap();
    gl.feedback_buffer(256, FeedbackType::D3, 1).unwrap();
    for mode in [RenderMode::Select, RenderMode::Feedback] {
        gl.render_mode(mode).unwrap();
        gl.color(1.0, 1.0, 1.0, 1.0);
        gl.rect(-1.0, -1.0, 1.0, 1.0).unwrap();
        let r = gl.render_mode(RenderMode::Render).unwrap();
        assert!(r.count > 0, "{mode:?} saw the rectangle");
        let img = gl.read_image();
        assert!(img.pixels().all(|p| p.0 == [0, 0, 0, 0]), "{mode:?} drew");
    }
    gl.rect(-1.0, -1.0, 1.0, 1.0).unwrap();
    assert_eq!(gl.read_image().get_pixel(8, 8).0, [255, 255, 255, 255]);
}

#[test]
fn name_stack_and_pass_through_are_compiled_render_mode_is_not() {
    let mut gl = ctx(16, 16);
    gl.select_buffer(32, 1).unwrap();
    gl.feedback_buffer(32, FeedbackType::D2, 2).unwrap();
    gl.new_list(1, ListMode::Compile).unwrap();
    gl.init_names().unwrap();
    gl.push_name(8).unwrap();
    gl.load_name(9).unwrap();
    point(&mut gl, 0.0);
    gl.pop_name().unwrap();
    gl.pass_through(4.0).unwrap();
    // Executed immediately, not compiled (§5.4).
    gl.render_mode(RenderMode::Select).unwrap();
    gl.end_list().unwrap();
    assert_eq!(gl.current_render_mode(), RenderMode::Select);
    assert_eq!(gl.name_stack(), &[] as &[u32], "compiling did not execute");
    gl.call_list(1).unwrap();
    let (n, v) = select_values(gl.render_mode(RenderMode::Feedback).unwrap());
    assert_eq!((n, v), (1, vec![1, 2147483648, 2147483648, 9]));
    gl.call_list(1).unwrap();
    let (n, v) = feedback_values(gl.render_mode(RenderMode::Render).unwrap());
    let pt = GL_PASS_THROUGH_TOKEN as f32;
    assert_eq!((n, v), (5, vec![GL_POINT_TOKEN as f32, 8.0, 8.0, pt, 4.0]));
}

/// Pixel commands in feedback mode give their tokens and the raster
/// position (values measured on Mesa 22.3.6, 64×64 window); glBitmap still
/// moves the raster position; nothing is drawn; a valid glRasterPos and
/// glWindowPos are selection hits at their window z (§5.2, §5.3).
#[test]
fn raster_position_commands_in_selection_and_feedback() {
    let mut gl = ctx(64, 64);
    gl.feedback_buffer(64, FeedbackType::D3, 1).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    gl.raster_pos(0.25, -0.5, 0.0, 1.0).unwrap();
    gl.bitmap(8, 8, 0.0, 0.0, 10.0, 2.0, Some(&[0xff; 8]))
        .unwrap();
    gl.draw_pixels(1, 1, PixelFormat::Rgba, PixelType::UnsignedByte, &[255; 4])
        .unwrap();
    gl.copy_pixels(0, 0, 2, 2, GL_COLOR).unwrap();
    let (n, v) = feedback_values(gl.render_mode(RenderMode::Render).unwrap());
    let want = [
        GL_BITMAP_TOKEN as f32,
        40.0,
        16.0,
        0.5,
        GL_DRAW_PIXEL_TOKEN as f32,
        50.0,
        18.0,
        0.5,
        GL_COPY_PIXEL_TOKEN as f32,
        50.0,
        18.0,
        0.5,
    ];
    assert_eq!((n, &v[..]), (12, &want[..]));
    assert!(gl.read_image().pixels().all(|p| p.0 == [0; 4]), "drawn");

    gl.select_buffer(16, 1).unwrap();
    gl.render_mode(RenderMode::Select).unwrap();
    gl.init_names().unwrap();
    gl.push_name(7).unwrap();
    gl.raster_pos(0.0, 0.0, 0.3, 1.0).unwrap();
    gl.load_name(8).unwrap();
    gl.raster_pos(5.0, 0.0, 0.0, 1.0).unwrap(); // outside: no hit
    gl.load_name(9).unwrap();
    gl.window_pos(3.0, 4.0, 0.25).unwrap();
    let (n, v) = select_values(gl.render_mode(RenderMode::Render).unwrap());
    assert_eq!(n, 2);
    assert_eq!(
        v,
        [1, 2791728639, 2791728639, 7, 1, 1073741824, 1073741824, 9]
    );
}

/// GL 1.5 §5.3: GL_LINE_RESET_TOKEN marks a line where the stipple
/// restarts. A LINE-mode outline restarts it as llvmpipe does (per
/// triangle, but once per quad and polygon), and Mesa 22.3 reports that
/// on the first edge of each restart, stippling enabled or not; line
/// primitives always give GL_LINE_TOKEN.
#[test]
fn outline_edges_report_the_stipple_restart() {
    let tokens = |prim: Primitive, n: usize, outline: bool| -> Vec<u32> {
        let mut gl = common::ctx(64, 48);
        gl.feedback_buffer(1000, FeedbackType::D2, 1).unwrap();
        gl.render_mode(RenderMode::Feedback).unwrap();
        if outline {
            gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line)
                .unwrap();
        }
        let v = [
            [0.0, 0.0],
            [0.5, 0.0],
            [0.0, 0.5],
            [0.5, 0.5],
            [0.2, 0.9],
            [0.9, 0.2],
        ];
        gl.begin(prim).unwrap();
        for p in v.iter().take(n) {
            gl.vertex(p[0], p[1], 0.0, 1.0);
        }
        gl.end().unwrap();
        let (_, vals) = feedback_values(gl.render_mode(RenderMode::Render).unwrap());
        // Each line record: token, two 2D vertices.
        vals.chunks(5).map(|c| c[0] as u32).collect()
    };
    let (l, r) = (GL_LINE_TOKEN, GL_LINE_RESET_TOKEN);
    assert_eq!(tokens(Primitive::Triangles, 6, true), [r, l, l, r, l, l]);
    assert_eq!(tokens(Primitive::Quads, 4, true), [r, l, l, l]);
    assert_eq!(tokens(Primitive::Polygon, 6, true), [r, l, l, l, l, l]);
    assert_eq!(tokens(Primitive::LineStrip, 4, false), [l, l, l]);
    assert_eq!(tokens(Primitive::Lines, 4, false), [l, l]);
}

/// Feedback of LINE and POINT polygons honours the edge flags (§3.5.4,
/// §5.3: feedback reports the primitives that would be rasterized): an
/// edge whose first vertex's flag is clear is not fed back, as it is not
/// drawn. (Mesa 22.3 feeds back nothing at all once any edge flag was
/// given, even all true; it draws the right edges in render mode.)
#[test]
fn unfilled_feedback_honours_edge_flags() {
    let run = |mode: PolygonMode, flags: [bool; 3]| -> Vec<f32> {
        let mut gl = ctx(64, 48);
        gl.polygon_mode(Face::FrontAndBack, mode).unwrap();
        gl.feedback_buffer(1000, FeedbackType::D2, 1).unwrap();
        gl.render_mode(RenderMode::Feedback).unwrap();
        gl.begin(Primitive::Triangles).unwrap();
        for (k, p) in [[0.0, 0.0], [0.5, 0.0], [0.0, 0.5]].iter().enumerate() {
            gl.edge_flag(flags[k]);
            gl.vertex(p[0], p[1], 0.0, 1.0);
        }
        gl.end().unwrap();
        feedback_values(gl.render_mode(RenderMode::Render).unwrap()).1
    };
    let (r, l, p) = (
        GL_LINE_RESET_TOKEN as f32,
        GL_LINE_TOKEN as f32,
        GL_POINT_TOKEN as f32,
    );
    // Edges 2→0 and 0→1 (flags of vertices 2 and 0); 1→2 is not drawn.
    assert_eq!(
        run(PolygonMode::Line, [true, false, true]),
        [r, 32.0, 36.0, 32.0, 24.0, l, 32.0, 24.0, 48.0, 24.0]
    );
    assert_eq!(run(PolygonMode::Line, [false; 3]), Vec::<f32>::new());
    assert_eq!(
        run(PolygonMode::Point, [false, true, false]),
        [p, 48.0, 24.0]
    );
    assert_eq!(run(PolygonMode::Line, [true; 3]).len(), 15);
}

/// Under GL_FLAT every fed-back vertex carries the provoking vertex's
/// colour (§2.14.8 clips colours after flatshading; §5.3 returns those):
/// a filled triangle, a line, and the vertices the clipper makes. Mesa
/// 22.3 does so for LINE/POINT polygons only; classic Mesa's swrast
/// feedback did so for all primitives.
#[test]
fn flat_shaded_feedback_reports_the_provoking_colour() {
    let mut gl = ctx(64, 48);
    gl.shade_model(ShadeModel::Flat).unwrap();
    gl.feedback_buffer(1000, FeedbackType::D3Color, 1).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    let tri = |gl: &mut Context, x0: f32| {
        gl.begin(Primitive::Triangles).unwrap();
        gl.color(1.0, 0.0, 0.0, 1.0);
        gl.vertex(x0, 0.0, 0.0, 1.0);
        gl.color(0.0, 1.0, 0.0, 1.0);
        gl.vertex(0.5, 0.0, 0.0, 1.0);
        gl.color(0.0, 0.0, 1.0, 1.0);
        gl.vertex(0.0, 0.5, 0.0, 1.0);
        gl.end().unwrap();
    };
    tri(&mut gl, 0.0); // inside
    tri(&mut gl, -1.5); // clipped on the left: two triangles
    gl.begin(Primitive::Lines).unwrap();
    gl.color(1.0, 0.0, 0.0, 1.0);
    gl.vertex(-1.5, 0.0, 0.0, 1.0); // clipped
    gl.color(0.0, 1.0, 0.0, 1.0);
    gl.vertex(0.5, 0.0, 0.0, 1.0);
    gl.end().unwrap();
    let (_, v) = feedback_values(gl.render_mode(RenderMode::Render).unwrap());
    let mut i = 0;
    let mut colours = Vec::new();
    while i < v.len() {
        let n = if v[i] == GL_POLYGON_TOKEN as f32 {
            i += 1;
            v[i] as usize
        } else {
            assert_eq!(v[i], GL_LINE_TOKEN as f32);
            2
        };
        i += 1;
        for _ in 0..n {
            colours.push([v[i + 3], v[i + 4], v[i + 5], v[i + 6]]);
            i += 7;
        }
    }
    let blue = [0.0, 0.0, 1.0, 1.0];
    let green = [0.0, 1.0, 0.0, 1.0];
    assert_eq!(colours.len(), 3 + 6 + 2, "{v:?}");
    assert!(colours[..9].iter().all(|c| *c == blue), "{colours:?}");
    assert_eq!(&colours[9..], [green, green]);
}

/// A LINE-mode quad clipped at the top and bottom: each of its triangles
/// is clipped on its own, and Mesa's clipper restarts the stipple on the
/// first piece of each; a piece that draws no edge hands the restart on
/// to the next line. Measured on Mesa 22.3: GL_LINE_RESET_TOKEN on both
/// the left and the right edge (then a plain line primitive keeps
/// GL_LINE_TOKEN).
#[test]
fn clipped_outline_restarts_carry_over_to_the_next_edge() {
    let mut gl = ctx(64, 48);
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line)
        .unwrap();
    gl.feedback_buffer(1000, FeedbackType::D2, 1).unwrap();
    gl.render_mode(RenderMode::Feedback).unwrap();
    gl.begin(Primitive::Quads).unwrap();
    for p in [[-0.5, -1.5], [0.5, -1.5], [0.5, 1.5], [-0.5, 1.5]] {
        gl.vertex(p[0], p[1], 0.0, 1.0);
    }
    gl.end().unwrap();
    gl.begin(Primitive::Lines).unwrap();
    gl.vertex(0.0, 0.0, 0.0, 1.0);
    gl.vertex(0.5, 0.5, 0.0, 1.0);
    gl.end().unwrap();
    let (_, v) = feedback_values(gl.render_mode(RenderMode::Render).unwrap());
    let (r, l) = (GL_LINE_RESET_TOKEN as f32, GL_LINE_TOKEN as f32);
    assert_eq!(
        v,
        [r, 16.0, 48.0, 16.0, 0.0, r, 48.0, 0.0, 48.0, 48.0, l, 32.0, 24.0, 48.0, 36.0]
    );
}
