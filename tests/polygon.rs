//! glPolygonMode and edge flags, the polygon stipple and user clip planes
//! through the Rust API: errors leave state unchanged, and the pixels are
//! the ones GL 1.5 §3.5 and §2.12 say.

mod common;

use common::{assert_same_state, ctx, px, snapshot, window_coords};
use softgl::gl::*;
use softgl::*;

const WHITE: [u8; 4] = [255; 4];

fn lit(gl: &mut Context, x: u32, y: u32) -> bool {
    px(&gl.read_image(), x, y) != [0, 0, 0, 0]
}

fn count(gl: &mut Context) -> usize {
    let img = gl.read_image();
    img.pixels().filter(|p| p.0 != [0, 0, 0, 0]).count()
}

fn quad(gl: &mut Context, mode: Primitive, v: &[(f32, f32)]) {
    gl.begin(mode).unwrap();
    for &(x, y) in v {
        gl.vertex(x, y, 0.0, 1.0);
    }
    gl.end().unwrap();
}

#[test]
fn polygon_mode_errors_change_nothing() {
    let mut gl = ctx(8, 8);
    let before = snapshot(&gl);
    assert_eq!(Face::try_from(GL_LEFT), Err(Error::InvalidEnum));
    assert_eq!(PolygonMode::try_from(GL_FILL + 1), Err(Error::InvalidEnum));
    gl.begin(Primitive::Triangles).unwrap();
    assert_eq!(
        gl.polygon_mode(Face::Front, PolygonMode::Line),
        Err(Error::InvalidOperation)
    );
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "glPolygonMode inside begin/end");
    gl.polygon_mode(Face::Back, PolygonMode::Point).unwrap();
    assert_eq!(
        gl.get_integers(GL_POLYGON_MODE),
        Ok(vec![GL_FILL as i32, GL_POINT as i32])
    );
}

#[test]
fn line_mode_draws_the_boundary_of_quads_and_polygons_only() {
    let mut gl = ctx(32, 32);
    window_coords(&mut gl);
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line)
        .unwrap();
    let sq = [(4.5, 4.5), (26.5, 4.5), (26.5, 26.5), (4.5, 26.5)];
    for mode in [Primitive::Quads, Primitive::Polygon] {
        gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
        quad(&mut gl, mode, &sq);
        // The outline: the four sides, no diagonal.
        assert!(lit(&mut gl, 15, 4) && lit(&mut gl, 26, 15), "{mode:?}");
        assert!(lit(&mut gl, 15, 26) && lit(&mut gl, 4, 15), "{mode:?}");
        assert!(!lit(&mut gl, 15, 15) && !lit(&mut gl, 16, 16), "{mode:?}");
        assert_eq!(count(&mut gl), 4 * 22, "{mode:?}");
    }
    // A triangle fan draws its inner spokes (§2.6.2: edge flags apply to
    // independent triangles, quads and polygons).
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    quad(&mut gl, Primitive::TriangleFan, &sq);
    assert!(lit(&mut gl, 15, 15));
}

#[test]
fn edge_flags_hide_the_edge_from_their_vertex() {
    let mut gl = ctx(32, 32);
    window_coords(&mut gl);
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line)
        .unwrap();
    gl.begin(Primitive::Triangles).unwrap();
    gl.edge_flag(true);
    gl.vertex(4.5, 4.5, 0.0, 1.0);
    gl.edge_flag(false);
    gl.vertex(26.5, 4.5, 0.0, 1.0); // hides 26,4 → 4,26
    gl.edge_flag(true);
    gl.vertex(4.5, 26.5, 0.0, 1.0);
    gl.end().unwrap();
    assert!(lit(&mut gl, 15, 4), "bottom edge");
    assert!(lit(&mut gl, 4, 15), "left edge");
    assert!(
        !lit(&mut gl, 15, 15) && !lit(&mut gl, 16, 15),
        "hypotenuse hidden"
    );
    assert_eq!(gl.get_booleans(GL_EDGE_FLAG), Ok(vec![true]));
    // In POINT mode the same flag removes the vertex.
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Point)
        .unwrap();
    gl.begin(Primitive::Triangles).unwrap();
    gl.vertex(4.5, 4.5, 0.0, 1.0);
    gl.edge_flag(false);
    gl.vertex(26.5, 4.5, 0.0, 1.0);
    gl.edge_flag(true);
    gl.vertex(4.5, 26.5, 0.0, 1.0);
    gl.end().unwrap();
    assert!(lit(&mut gl, 4, 4) && lit(&mut gl, 4, 26) && !lit(&mut gl, 26, 4));
    assert_eq!(count(&mut gl), 2);
}

#[test]
fn front_and_back_modes_follow_the_facing() {
    let mut gl = ctx(32, 32);
    window_coords(&mut gl);
    gl.polygon_mode(Face::Front, PolygonMode::Fill).unwrap();
    gl.polygon_mode(Face::Back, PolygonMode::Line).unwrap();
    let ccw = [(4.5, 4.5), (26.5, 4.5), (26.5, 26.5), (4.5, 26.5)];
    quad(&mut gl, Primitive::Quads, &ccw);
    assert!(lit(&mut gl, 15, 15), "front face filled");
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    let cw = [ccw[0], ccw[3], ccw[2], ccw[1]];
    quad(&mut gl, Primitive::Quads, &cw);
    assert!(
        !lit(&mut gl, 15, 15) && lit(&mut gl, 15, 4),
        "back face outlined"
    );
    // Culling decides before the mode: culled back faces draw nothing.
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.enable(Cap::CullFace).unwrap();
    quad(&mut gl, Primitive::Quads, &cw);
    assert_eq!(count(&mut gl), 0);
}

#[test]
fn polygon_offset_line_moves_outlines_only_when_enabled() {
    let mut gl = ctx(16, 16);
    window_coords(&mut gl);
    gl.enable(Cap::DepthTest).unwrap();
    gl.depth_func(CompareFunc::Always).unwrap();
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line)
        .unwrap();
    gl.polygon_offset(0.0, 8.0).unwrap();
    let sq = [(2.5, 2.5), (12.5, 2.5), (12.5, 12.5), (2.5, 12.5)];
    let depth_at = |gl: &mut Context| {
        let mut d = [0u8; 4];
        gl.read_pixels(
            6,
            2,
            1,
            1,
            PixelFormat::DepthComponent,
            PixelType::UnsignedInt,
            &mut d,
        )
        .unwrap();
        u32::from_ne_bytes(d) >> 8
    };
    quad(&mut gl, Primitive::Quads, &sq);
    let plain = depth_at(&mut gl);
    assert_eq!(plain, 8_388_608);
    // GL_POLYGON_OFFSET_FILL does not apply to LINE mode.
    gl.enable(Cap::PolygonOffset(0)).unwrap();
    quad(&mut gl, Primitive::Quads, &sq);
    assert_eq!(depth_at(&mut gl), plain);
    gl.enable(Cap::PolygonOffset(1)).unwrap();
    quad(&mut gl, Primitive::Quads, &sq);
    // 8 units of 2 LSB each (llvmpipe, FINDINGS §3.5): 0.5 + 16/(2^24 − 1)
    // in float, quantized — 8388623 on Mesa too.
    assert_eq!(depth_at(&mut gl), 8_388_623);
}

#[test]
fn stipple_masks_filled_polygons_in_window_coordinates() {
    let mut gl = ctx(64, 64);
    window_coords(&mut gl);
    // Only column 3 of row 5.
    let mut pat = [0u8; 128];
    pat[5 * 4] = 0x10;
    gl.polygon_stipple(&pat).unwrap();
    gl.enable(Cap::PolygonStipple).unwrap();
    gl.rect(0.0, 0.0, 64.0, 64.0).unwrap();
    let img = gl.read_image();
    for (x, y) in [(3, 5), (35, 5), (3, 37), (35, 37)] {
        assert_eq!(px(&img, x, y), WHITE, "({x}, {y})");
    }
    assert_eq!(count(&mut gl), 4);
    // Lines are not stippled.
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    quad(&mut gl, Primitive::Lines, &[(0.5, 10.5), (40.5, 10.5)]);
    assert_eq!(count(&mut gl), 40);
    // Disabled: no mask.
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.disable(Cap::PolygonStipple).unwrap();
    gl.rect(0.0, 0.0, 64.0, 64.0).unwrap();
    assert_eq!(count(&mut gl), 64 * 64);
}

#[test]
fn stipple_unpack_and_pack_follow_the_pixel_store() {
    let mut gl = ctx(4, 4);
    let mut pat = [0u8; 128];
    for (i, b) in pat.iter_mut().enumerate() {
        *b = (i * 29 + 7) as u8;
    }
    // Too short a buffer: refused, pattern unchanged.
    let before = snapshot(&gl);
    assert_eq!(
        gl.polygon_stipple(&pat[..127]),
        Err(Error::InvalidOperation)
    );
    assert_same_state(&before, &snapshot(&gl), "short glPolygonStipple");
    let mut out = [0u8; 128];
    gl.get_polygon_stipple(&mut out).unwrap();
    assert_eq!(out, [0xff; 128], "the initial pattern is all ones");
    assert_eq!(
        gl.get_polygon_stipple(&mut [0u8; 127]),
        Err(Error::InvalidOperation)
    );
    // LSB_FIRST on unpack reverses each byte's bits.
    gl.pixel_store(GL_UNPACK_LSB_FIRST, 1.0).unwrap();
    gl.polygon_stipple(&pat).unwrap();
    gl.pixel_store(GL_UNPACK_LSB_FIRST, 0.0).unwrap();
    gl.get_polygon_stipple(&mut out).unwrap();
    let rev: Vec<u8> = pat.iter().map(|b| b.reverse_bits()).collect();
    assert_eq!(out.to_vec(), rev);
    // SKIP_PIXELS 4 shifts each row by half a byte.
    gl.pixel_store(GL_UNPACK_SKIP_PIXELS, 4.0).unwrap();
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 1.0).unwrap();
    assert_eq!(gl.polygon_stipple_bytes(false), 32 * 4 + 1);
    let mut src = vec![0u8; 32 * 5];
    gl.pixel_store(GL_UNPACK_ROW_LENGTH, 40.0).unwrap();
    for y in 0..32 {
        for k in 0..4 {
            let b = pat[y * 4 + k];
            src[y * 5 + k] |= b >> 4;
            src[y * 5 + k + 1] |= b << 4;
        }
    }
    gl.polygon_stipple(&src).unwrap();
    gl.get_polygon_stipple(&mut out).unwrap();
    assert_eq!(out, pat);
}

#[test]
fn clip_plane_errors_and_queries() {
    let mut gl = ctx(8, 8);
    let before = snapshot(&gl);
    assert_eq!(
        gl.clip_plane(GL_CLIP_PLANE0 + 8, [1.0; 4]),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        gl.get_clip_plane(GL_CLIP_PLANE0 - 1),
        Err(Error::InvalidEnum)
    );
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.clip_plane(GL_CLIP_PLANE0, [1.0; 4]),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.get_clip_plane(GL_CLIP_PLANE0),
        Err(Error::InvalidOperation)
    );
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "failed glClipPlane");
    assert_eq!(gl.get_clip_plane(GL_CLIP_PLANE0 + 7), Ok([0.0; 4]));
    assert_eq!(gl.get_integers(GL_MAX_CLIP_PLANES), Ok(vec![8]));
    // Stored in eye coordinates: under a scale by 2 in x, x ≥ 1 is x_eye ≥ 2.
    gl.scale(2.0, 1.0, 1.0).unwrap();
    gl.clip_plane(GL_CLIP_PLANE0 + 3, [1.0, 0.0, 0.0, -1.0])
        .unwrap();
    assert_eq!(
        gl.get_clip_plane(GL_CLIP_PLANE0 + 3),
        Ok([0.5, 0.0, 0.0, -1.0])
    );
    gl.enable(Cap::ClipPlane(3)).unwrap();
    assert!(gl.is_enabled(Cap::ClipPlane(3)));
    assert!(gl.eye_point_inside_clip_planes([2.5, 0.0, 0.0, 1.0]));
    assert!(!gl.eye_point_inside_clip_planes([1.5, 0.0, 0.0, 1.0]));
    gl.disable(Cap::ClipPlane(3)).unwrap();
    assert!(gl.eye_point_inside_clip_planes([1.5, 0.0, 0.0, 1.0]));
}

#[test]
fn user_planes_clip_points_lines_and_polygons() {
    let mut gl = ctx(32, 32);
    window_coords(&mut gl);
    // Keep x ≤ 16 (window x under the identity modelview and ortho).
    gl.clip_plane(GL_CLIP_PLANE0 + 2, [-1.0, 0.0, 0.0, 16.0])
        .unwrap();
    gl.enable(Cap::ClipPlane(2)).unwrap();
    gl.rect(0.0, 0.0, 32.0, 32.0).unwrap();
    assert_eq!(count(&mut gl), 16 * 32);
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    quad(&mut gl, Primitive::Lines, &[(0.5, 3.5), (31.5, 3.5)]);
    assert!(lit(&mut gl, 15, 3) && !lit(&mut gl, 16, 3));
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    quad(&mut gl, Primitive::Points, &[(10.5, 10.5), (20.5, 10.5)]);
    assert!(lit(&mut gl, 10, 10) && !lit(&mut gl, 20, 10));
    // The edge along a user plane is drawn in LINE mode.
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line)
        .unwrap();
    quad(
        &mut gl,
        Primitive::Quads,
        &[(4.5, 4.5), (28.5, 4.5), (28.5, 28.5), (4.5, 28.5)],
    );
    assert!(lit(&mut gl, 15, 16), "new edge at x = 16");
    // Disabled again: nothing is clipped.
    gl.disable(Cap::ClipPlane(2)).unwrap();
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Fill)
        .unwrap();
    gl.rect(0.0, 0.0, 32.0, 32.0).unwrap();
    assert_eq!(count(&mut gl), 32 * 32);
}

/// A smooth quad whose colours show the diagonal it is split along.
fn colour_quad(gl: &mut Context) -> image::RgbaImage {
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.begin(Primitive::Quads).unwrap();
    for (i, (x, y)) in [(2.5, 2.5), (29.5, 3.5), (28.5, 29.5), (3.5, 28.5)]
        .into_iter()
        .enumerate()
    {
        let c = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 1.0],
        ][i];
        gl.color(c[0], c[1], c[2], 1.0);
        gl.vertex(x, y, 0.0, 1.0);
    }
    gl.end().unwrap();
    gl.read_image()
}

#[test]
fn a_culled_face_takes_the_other_faces_mode() {
    let mut gl = ctx(32, 32);
    window_coords(&mut gl);
    let filled = colour_quad(&mut gl);
    // Back faces outlined: the quad goes through the unfilled stage, which
    // splits it along the other diagonal (Mesa's draw pipeline).
    gl.polygon_mode(Face::Back, PolygonMode::Line).unwrap();
    let unfilled = colour_quad(&mut gl);
    assert_ne!(filled, unfilled);
    // Culling back faces makes the back mode irrelevant: drawn as FILL.
    gl.enable(Cap::CullFace).unwrap();
    assert_eq!(colour_quad(&mut gl), filled);
}

/// GL_POLYGON_SMOOTH is state only: llvmpipe draws such polygons aliased
/// (measured: the same pixels with and without it, also under
/// GL_SRC_ALPHA_SATURATE blending).
#[test]
fn polygon_smooth_is_state_only() {
    let mut gl = ctx(32, 32);
    window_coords(&mut gl);
    let plain = colour_quad(&mut gl);
    gl.enable(Cap::PolygonSmooth).unwrap();
    assert!(gl.is_enabled(Cap::PolygonSmooth));
    assert_eq!(gl.get_booleans(GL_POLYGON_SMOOTH), Ok(vec![true]));
    assert_eq!(colour_quad(&mut gl), plain);
}

/// The line stipple runs on around a quad's or polygon's outline and
/// restarts at each independent triangle, as Mesa's decomposition flags it
/// (draw_decompose's DRAW_PIPE_RESET_STIPPLE): a LINE-mode primitive looks
/// like the stippled line strip over its edges in the unfilled stage's
/// order, with one stipple run per polygon.
#[test]
fn stippled_outlines_run_the_pattern_around_each_polygon() {
    let mut gl = ctx(48, 48);
    window_coords(&mut gl);
    gl.line_stipple(1, 0x0F3F).unwrap();
    gl.enable(Cap::LineStipple).unwrap();
    let [a, b, c, d] = [(4.5, 5.5), (41.5, 4.5), (42.5, 40.5), (5.5, 41.5)];
    type Strip = Vec<(f32, f32)>;
    // (mode, its vertices, the strips its outline must equal)
    let cases: [(Primitive, Strip, Vec<Strip>); 4] = [
        // Quads split along 1–3: (0,1,3) draws 3→0, 0→1; (1,2,3) 1→2, 2→3.
        (
            Primitive::Quads,
            vec![a, b, c, d],
            vec![vec![d, a, b, c, d]],
        ),
        // A polygon's fan (i+1, i+2, 0): 0→1, 1→2, …, n−1→0.
        (
            Primitive::Polygon,
            vec![a, b, c, d],
            vec![vec![a, b, c, d, a]],
        ),
        // Two independent triangles: 2→0, 0→1, 1→2 each, each its own run.
        (
            Primitive::Triangles,
            vec![a, b, c, a, c, d],
            vec![vec![c, a, b, c], vec![d, a, c, d]],
        ),
        // Two quads in one batch: one run each.
        (
            Primitive::Quads,
            vec![a, b, (23.5, 22.5), d, (24.5, 23.5), b, c, d],
            vec![
                vec![d, a, b, (23.5, 22.5), d],
                vec![d, (24.5, 23.5), b, c, d],
            ],
        ),
    ];
    for (mode, verts, strips) in cases {
        gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line)
            .unwrap();
        gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
        quad(&mut gl, mode, &verts);
        let outline = gl.read_image();
        gl.polygon_mode(Face::FrontAndBack, PolygonMode::Fill)
            .unwrap();
        gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
        for s in &strips {
            quad(&mut gl, Primitive::LineStrip, s);
        }
        let lines = gl.read_image();
        assert!(
            lines.pixels().any(|p| p.0 == WHITE),
            "{mode:?}: the strips draw something"
        );
        assert!(
            outline == lines,
            "{mode:?}: the LINE-mode outline differs from its stippled edges as one strip per polygon"
        );
    }
}

/// A fogged quad whose far corners are 1 and 3 shows its diagonal. Mesa's
/// state tracker turns smooth GL_QUADS of glBegin/glEnd and glDrawArrays
/// into triangles (0,1,2), (0,2,3); flat ones, glDrawElements' and display
/// lists' reach llvmpipe as quads, split (0,1,3), (1,2,3) (measured).
#[test]
fn quads_split_along_the_diagonal_mesa_takes() {
    let mut gl = ctx(64, 64);
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 5.0).unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.translate(0.0, 0.0, -2.5).unwrap();
    gl.enable(Cap::Fog).unwrap();
    gl.fog(GL_FOG_MODE, &[GL_LINEAR as f32]).unwrap();
    gl.fog(GL_FOG_START, &[1.5]).unwrap();
    gl.fog(GL_FOG_END, &[3.5]).unwrap();
    gl.fog(GL_FOG_COLOR, &[0.0, 0.0, 1.0, 1.0]).unwrap();
    let pos: [f32; 12] = [
        -0.8, -0.8, 0.8, 0.8, -0.8, -0.8, 0.8, 0.8, 0.8, -0.8, 0.8, -0.8,
    ];
    let col: [f32; 12] = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0];
    let begin_end = |gl: &mut Context, mode: Primitive, idx: &[usize]| {
        gl.begin(mode).unwrap();
        for &i in idx {
            gl.color(col[3 * i], col[3 * i + 1], col[3 * i + 2], 1.0);
            gl.vertex(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1.0);
        }
        gl.end().unwrap();
    };
    let image = |gl: &mut Context, draw: &dyn Fn(&mut Context)| {
        gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
        draw(gl);
        gl.read_image()
    };
    let split_02 = |gl: &mut Context| begin_end(gl, Primitive::Triangles, &[0, 1, 2, 0, 2, 3]);
    let split_13 = |gl: &mut Context| begin_end(gl, Primitive::Triangles, &[0, 1, 3, 1, 2, 3]);
    let quad = |gl: &mut Context| begin_end(gl, Primitive::Quads, &[0, 1, 2, 3]);
    gl.vertex_pointer(3, ArrayType::Float, 0, ArrayPointer::floats(&pos))
        .unwrap();
    gl.color_pointer(3, ArrayType::Float, 0, ArrayPointer::floats(&col))
        .unwrap();
    gl.enable_client_state(ClientArray::Vertex).unwrap();
    gl.enable_client_state(ClientArray::Color).unwrap();
    gl.new_list(1, ListMode::Compile).unwrap();
    quad(&mut gl);
    gl.end_list().unwrap();
    for shade in [ShadeModel::Smooth, ShadeModel::Flat] {
        gl.shade_model(shade).unwrap();
        let (t02, t13) = (image(&mut gl, &split_02), image(&mut gl, &split_13));
        assert!(t02 != t13, "{shade:?}: the diagonal must show");
        let converted = if shade == ShadeModel::Smooth {
            &t02
        } else {
            &t13
        };
        type Draw<'a> = &'a dyn Fn(&mut Context);
        let cases: [(&str, Draw, &image::RgbaImage); 4] = [
            ("glBegin/glEnd", &quad, converted),
            (
                "glDrawArrays",
                &|gl: &mut Context| gl.draw_arrays(Primitive::Quads, 0, 4).unwrap(),
                converted,
            ),
            (
                "glDrawElements",
                &|gl: &mut Context| {
                    gl.draw_elements(Primitive::Quads, Elements::U8(&[0, 1, 2, 3]))
                        .unwrap()
                },
                &t13,
            ),
            (
                "glCallList",
                &|gl: &mut Context| gl.call_list(1).unwrap(),
                &t13,
            ),
        ];
        for (what, draw, want) in cases {
            assert!(
                image(&mut gl, draw) == *want,
                "{shade:?} {what}: the quad's diagonal differs from Mesa's"
            );
        }
    }
}

/// A twisted quad-strip quad shows which of its two triangles is drawn
/// last: llvmpipe draws (0,1,3) then (2,0,3); through the clipper Mesa's
/// draw pipeline draws (2,0,3) first.
#[test]
fn quad_strip_triangles_come_in_mesa_order() {
    let mut gl = ctx(64, 64);
    let col: [[f32; 3]; 4] = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 1.0, 1.0],
    ];
    for (s, first, second) in [(0.8f32, [0, 1, 3], [2, 0, 3]), (1.2, [2, 0, 3], [0, 1, 3])] {
        // The strip's quad (0, 1, 3, 2) runs twisted: 0 and 3 swap sides.
        let pos: [[f32; 2]; 4] = [[-s, -s], [s, -s], [s, s], [-s, s]];
        let draw = |gl: &mut Context, mode: Primitive, idx: &[usize]| {
            gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
            gl.begin(mode).unwrap();
            for &i in idx {
                gl.color(col[i][0], col[i][1], col[i][2], 1.0);
                gl.vertex(pos[i][0], pos[i][1], 0.0, 1.0);
            }
            gl.end().unwrap();
            gl.read_image()
        };
        let strip = draw(&mut gl, Primitive::QuadStrip, &[0, 1, 2, 3]);
        let mut tris = first.to_vec();
        tris.extend_from_slice(&second);
        let want = draw(&mut gl, Primitive::Triangles, &tris);
        tris.rotate_left(3);
        let other = draw(&mut gl, Primitive::Triangles, &tris);
        assert!(want != other, "size {s}: the order must show");
        assert!(
            strip == want,
            "size {s}: the strip's triangles in the wrong order"
        );
    }
}
