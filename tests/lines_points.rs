//! glLineWidth, glLineStipple, glPointParameter and the smooth-line/point
//! capabilities through the Rust API: every error of the reference pages
//! (with the erroring command changing nothing), the queries, and pixel
//! checks of the rules softgl copies from llvmpipe (FINDINGS §4 and the
//! measurements in src/raster/lines.rs, points.rs).

mod common;

use common::{assert_same_state, ctx, px, snapshot, window_coords};
use softgl::gl::*;
use softgl::*;

#[test]
fn line_width_errors() {
    let mut gl = ctx(4, 4);
    for bad in [0.0, -1.0, -0.0, f32::NAN, f32::NEG_INFINITY] {
        let before = snapshot(&gl);
        assert_eq!(gl.line_width(bad), Err(Error::InvalidValue), "{bad}");
        assert_same_state(&before, &snapshot(&gl), "glLineWidth(bad)");
    }
    gl.begin(Primitive::Lines).unwrap();
    assert_eq!(gl.line_width(2.0), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_eq!(gl.get_floats(GL_LINE_WIDTH).unwrap(), vec![1.0]);
    gl.line_width(3.5).unwrap();
    assert_eq!(gl.get_floats(GL_LINE_WIDTH).unwrap(), vec![3.5]);
    gl.line_width(1000.0).unwrap();
    assert_eq!(gl.get_floats(GL_LINE_WIDTH).unwrap(), vec![1000.0]);
}

#[test]
fn line_stipple_clamps_its_factor() {
    let mut gl = ctx(4, 4);
    assert_eq!(
        gl.get_integers(GL_LINE_STIPPLE_PATTERN).unwrap(),
        vec![0xFFFF]
    );
    assert_eq!(gl.get_integers(GL_LINE_STIPPLE_REPEAT).unwrap(), vec![1]);
    for (factor, want) in [
        (0, 1),
        (-3, 1),
        (1, 1),
        (256, 256),
        (257, 256),
        (i32::MAX, 256),
    ] {
        gl.line_stipple(factor, 0x0F0F).unwrap();
        assert_eq!(
            gl.get_integers(GL_LINE_STIPPLE_REPEAT).unwrap(),
            vec![want],
            "factor {factor}"
        );
    }
    let before = snapshot(&gl);
    gl.begin(Primitive::LineStrip).unwrap();
    assert_eq!(gl.line_stipple(3, 0x1111), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "glLineStipple in glBegin");
    assert_eq!(
        gl.get_integers(GL_LINE_STIPPLE_PATTERN).unwrap(),
        vec![0x0F0F]
    );
}

#[test]
fn point_parameter_errors() {
    let mut gl = ctx(4, 4);
    use PointParam::*;
    for p in [SizeMin, SizeMax, FadeThresholdSize] {
        for bad in [-1.0, -0.001, f32::NAN] {
            let before = snapshot(&gl);
            assert_eq!(gl.point_parameter(p, bad), Err(Error::InvalidValue));
            assert_eq!(gl.point_parameter_v(p, &[bad]), Err(Error::InvalidValue));
            assert_same_state(&before, &snapshot(&gl), "glPointParameter(bad)");
        }
    }
    // The single-valued form takes no vector parameter (refpage).
    assert_eq!(
        gl.point_parameter(DistanceAttenuation, 1.0),
        Err(Error::InvalidEnum)
    );
    // Too few values for the attenuation.
    assert_eq!(
        gl.point_parameter_v(DistanceAttenuation, &[1.0, 2.0]),
        Err(Error::InvalidValue)
    );
    // Any attenuation coefficients are accepted, negative ones too.
    gl.point_parameter_v(DistanceAttenuation, &[-1.0, 0.5, 2.0])
        .unwrap();
    assert_eq!(
        gl.get_floats(GL_POINT_DISTANCE_ATTENUATION).unwrap(),
        vec![-1.0, 0.5, 2.0]
    );
    let before = snapshot(&gl);
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.point_parameter(SizeMin, 2.0),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.point_parameter_v(DistanceAttenuation, &[1.0, 0.0, 0.0]),
        Err(Error::InvalidOperation)
    );
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "glPointParameter in glBegin");
    // Decoding: GL 2.0's GL_POINT_SPRITE_COORD_ORIGIN is not GL 1.5.
    for v in [GL_POINT_SIZE, 0x8CA0, 0] {
        assert_eq!(PointParam::try_from(v), Err(Error::InvalidEnum), "{v:#x}");
    }
    assert_eq!(
        PointParam::try_from(GL_POINT_FADE_THRESHOLD_SIZE),
        Ok(FadeThresholdSize)
    );
}

#[test]
fn line_and_point_queries() {
    let mut gl = ctx(4, 4);
    let f = |gl: &Context, p| gl.get_floats(p).unwrap();
    assert_eq!(f(&gl, GL_ALIASED_LINE_WIDTH_RANGE), vec![1.0, 255.0]);
    assert_eq!(f(&gl, GL_SMOOTH_LINE_WIDTH_RANGE), vec![1.0, 255.0]);
    assert_eq!(f(&gl, GL_ALIASED_POINT_SIZE_RANGE), vec![1.0, 255.0]);
    assert_eq!(f(&gl, GL_SMOOTH_POINT_SIZE_RANGE), vec![1.0, 255.0]);
    assert_eq!(f(&gl, GL_LINE_WIDTH_GRANULARITY), vec![0.1]);
    assert_eq!(f(&gl, GL_POINT_SIZE_GRANULARITY), vec![0.1]);
    assert_eq!(f(&gl, GL_POINT_SIZE_MIN), vec![0.0]);
    assert_eq!(f(&gl, GL_POINT_SIZE_MAX), vec![255.0]);
    assert_eq!(f(&gl, GL_POINT_FADE_THRESHOLD_SIZE), vec![1.0]);
    assert_eq!(f(&gl, GL_POINT_DISTANCE_ATTENUATION), vec![1.0, 0.0, 0.0]);
    for (gl_cap, cap) in [
        (GL_LINE_SMOOTH, Cap::LineSmooth),
        (GL_LINE_STIPPLE, Cap::LineStipple),
        (GL_POINT_SMOOTH, Cap::PointSmooth),
    ] {
        assert_eq!(gl.is_enabled_raw(gl_cap), Ok(false));
        gl.enable(cap).unwrap();
        assert_eq!(gl.is_enabled_raw(gl_cap), Ok(true));
        assert_eq!(gl.get_booleans(gl_cap).unwrap(), vec![true]);
        gl.disable(cap).unwrap();
        assert_eq!(gl.get_integers(gl_cap).unwrap(), vec![0]);
    }
    gl.point_parameter(PointParam::SizeMax, 12.5).unwrap();
    assert_eq!(f(&gl, GL_POINT_SIZE_MAX), vec![12.5]);
}

/// GL window pixels (x, y) with a non-zero red channel.
fn lit(gl: &mut Context) -> Vec<(u32, u32)> {
    let img = gl.read_image();
    let mut v = Vec::new();
    for y in 0..img.height() {
        for x in 0..img.width() {
            if px(&img, x, y)[0] != 0 {
                v.push((x, y));
            }
        }
    }
    v
}

fn line(gl: &mut Context, mode: Primitive, pts: &[(f32, f32)]) {
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.color(1.0, 1.0, 1.0, 1.0);
    gl.begin(mode).unwrap();
    for &(x, y) in pts {
        gl.vertex(x, y, 0.0, 1.0);
    }
    gl.end().unwrap();
}

#[test]
fn wide_lines_cover_the_rounded_width() {
    let mut gl = ctx(32, 32);
    window_coords(&mut gl);
    // x-major, width 3 (FINDINGS §4.3): x 2..9, rows 4..6.
    gl.line_width(3.0).unwrap();
    line(&mut gl, Primitive::Lines, &[(2.5, 5.5), (10.5, 5.5)]);
    let want: Vec<(u32, u32)> = (4..7).flat_map(|y| (2..10).map(move |x| (x, y))).collect();
    assert_eq!(lit(&mut gl), want);
    // Widths round half up to an integer, as llvmpipe (1.5 → 2, 2.5 → 3).
    for (w, rows) in [(1.4, 1), (1.5, 2), (2.5, 3), (4.5, 5)] {
        gl.line_width(w).unwrap();
        line(&mut gl, Primitive::Lines, &[(2.5, 15.5), (20.5, 15.5)]);
        let px = lit(&mut gl);
        assert_eq!(px.len(), 18 * rows, "width {w}");
    }
    // y-major width 2: two columns per row.
    gl.line_width(2.0).unwrap();
    line(&mut gl, Primitive::Lines, &[(10.5, 2.5), (10.5, 12.5)]);
    let px = lit(&mut gl);
    assert_eq!(px.len(), 10 * 2);
    assert!(px.iter().all(|&(x, _)| x == 9 || x == 10));
}

#[test]
fn stipple_continues_along_strips_and_restarts_per_segment() {
    let mut gl = ctx(64, 8);
    window_coords(&mut gl);
    gl.enable(Cap::LineStipple).unwrap();
    gl.line_stipple(1, 0x00FF).unwrap();
    let xs = |gl: &mut Context| lit(gl).into_iter().map(|(x, _)| x).collect::<Vec<_>>();
    let on = |runs: &[(u32, u32)]| runs.iter().flat_map(|&(a, b)| a..b).collect::<Vec<_>>();
    line(&mut gl, Primitive::Lines, &[(0.5, 2.5), (40.5, 2.5)]);
    assert_eq!(xs(&mut gl), on(&[(0, 8), (16, 24), (32, 40)]));
    // A strip through x = 20.5 continues the pattern.
    line(
        &mut gl,
        Primitive::LineStrip,
        &[(0.5, 2.5), (20.5, 2.5), (40.5, 2.5)],
    );
    assert_eq!(xs(&mut gl), on(&[(0, 8), (16, 24), (32, 40)]));
    // GL_LINES restarts it at every segment.
    line(
        &mut gl,
        Primitive::Lines,
        &[(0.5, 2.5), (20.5, 2.5), (20.5, 2.5), (40.5, 2.5)],
    );
    assert_eq!(xs(&mut gl), on(&[(0, 8), (16, 28), (36, 40)]));
    // The factor repeats each bit.
    gl.line_stipple(2, 0x00FF).unwrap();
    line(&mut gl, Primitive::Lines, &[(0.5, 2.5), (40.5, 2.5)]);
    assert_eq!(xs(&mut gl), on(&[(0, 16), (32, 40)]));
    // Disabled, the line is solid.
    gl.disable(Cap::LineStipple).unwrap();
    line(&mut gl, Primitive::Lines, &[(0.5, 2.5), (40.5, 2.5)]);
    assert_eq!(xs(&mut gl), on(&[(0, 40)]));
}

#[test]
fn smooth_lines_put_coverage_in_alpha() {
    let mut gl = ctx(32, 32);
    window_coords(&mut gl);
    gl.enable(Cap::LineSmooth).unwrap();
    line(&mut gl, Primitive::Lines, &[(10.5, 20.3), (20.5, 20.3)]);
    let img = gl.read_image();
    // 0.2 px from the centre of row 20: coverage 0.8; row 19 (0.8 px): 0.2;
    // the first column is half covered along the line (Mesa: 204, 51, 102).
    assert_eq!(px(&img, 15, 20)[3], 204);
    assert_eq!(px(&img, 15, 19)[3], 51);
    assert_eq!(px(&img, 10, 20)[3], 102);
    assert_eq!(px(&img, 15, 21)[3], 0);
    assert_eq!(px(&img, 15, 20)[0], 255, "colour is untouched");
}

#[test]
fn smooth_points_are_discs() {
    let mut gl = ctx(32, 32);
    window_coords(&mut gl);
    gl.enable(Cap::PointSmooth).unwrap();
    gl.point_size(7.0).unwrap();
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.color(1.0, 1.0, 1.0, 1.0);
    gl.begin(Primitive::Points).unwrap();
    gl.vertex(16.3, 16.6, 0.0, 1.0);
    gl.end().unwrap();
    let px = lit(&mut gl);
    // A disc of radius 3.5 (Mesa: 40 pixels at this position), not the
    // 7×7 square of an aliased point.
    assert_eq!(px.len(), 40);
    assert!(px.contains(&(16, 16)) && !px.contains(&(13, 13)));
}

#[test]
fn attenuated_points_shrink_with_depth() {
    let mut gl = ctx(64, 32);
    window_coords(&mut gl);
    gl.point_size(8.0).unwrap();
    gl.point_parameter_v(PointParam::DistanceAttenuation, &[0.5, 0.0, 0.01])
        .unwrap();
    // glOrtho(…, -1, 1) clips |z| > 1: move the eye along z with a
    // translation of the modelview only, as the depth that attenuates.
    let mut widths = Vec::new();
    for d in [0.0f32, 10.0, 20.0] {
        gl.load_identity().unwrap();
        gl.translate(0.0, 0.0, -d).unwrap();
        gl.matrix_mode(MatrixMode::Projection).unwrap();
        gl.load_identity().unwrap();
        gl.ortho(0.0, 64.0, 0.0, 32.0, -100.0, 100.0).unwrap();
        gl.matrix_mode(MatrixMode::Modelview).unwrap();
        gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
        gl.begin(Primitive::Points).unwrap();
        gl.vertex(20.5, 16.5, 0.0, 1.0);
        gl.end().unwrap();
        let n = lit(&mut gl).iter().filter(|&&(_, y)| y == 16).count();
        widths.push(n);
    }
    // 8/√(0.5 + 0.01 d²): 11.3 → 11, 6.5 → 7, 3.8 → 4 (measured on Mesa).
    assert_eq!(widths, vec![11, 7, 4]);
    // The clamp to GL_POINT_SIZE_MAX applies.
    gl.point_parameter(PointParam::SizeMax, 5.0).unwrap();
    gl.load_identity().unwrap();
    gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
    gl.begin(Primitive::Points).unwrap();
    gl.vertex(20.5, 16.5, 0.0, 1.0);
    gl.end().unwrap();
    assert_eq!(lit(&mut gl).len(), 25);
}

/// Lit pixels of the last frame: (inside the viewport 16..48², outside it).
fn lit_in_out(gl: &mut Context) -> (usize, usize) {
    let img = gl.read_image();
    let (mut inside, mut outside) = (0, 0);
    for (x, y, p) in img.enumerate_pixels() {
        if p.0 != [0, 0, 0, 0] {
            if (16..48).contains(&x) && (16..48).contains(&y) {
                inside += 1;
            } else {
                outside += 1;
            }
        }
    }
    (inside, outside)
}

/// The viewport does not scissor (GL 1.5 §2.11): a wide point or line whose
/// vertices pass the clip volume is rasterized whole, past the viewport's
/// edges, as llvmpipe does — also the points and lines of POINT- and
/// LINE-mode polygons; the scissor still holds them, and a point whose
/// centre is outside the clip volume is gone (§2.12). Filled triangles end
/// at the clip volume.
#[test]
fn wide_points_and_lines_are_not_held_to_the_viewport() {
    let mut gl = ctx(64, 64);
    gl.viewport(16, 16, 32, 32).unwrap();
    gl.point_size(8.0).unwrap();
    gl.line_width(8.0).unwrap();
    let draw = |gl: &mut Context, mode: Primitive, v: &[(f32, f32)]| {
        gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
        gl.begin(mode).unwrap();
        for &(x, y) in v {
            gl.vertex(x, y, 0.0, 1.0);
        }
        gl.end().unwrap();
        lit_in_out(gl)
    };
    // Centre at window x = 16 + 32·0.975 = 47.2: columns 43..=50, 3 outside.
    assert_eq!(draw(&mut gl, Primitive::Points, &[(0.95, 0.0)]), (40, 24));
    assert_eq!(
        draw(&mut gl, Primitive::Lines, &[(0.95, -0.5), (0.95, 0.5)]),
        (80, 48)
    );
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Point)
        .unwrap();
    let tri = [(0.95, 0.0), (0.0, 0.9), (0.0, -0.9)];
    assert_eq!(draw(&mut gl, Primitive::Triangles, &tri), (136, 56));
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line)
        .unwrap();
    let (_, outside) = draw(&mut gl, Primitive::Triangles, &tri);
    assert!(outside > 0, "LINE-mode edges reach past the viewport");
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Fill)
        .unwrap();
    let big = [(0.9, 0.0), (1.5, 0.9), (1.5, -0.9)];
    assert_eq!(draw(&mut gl, Primitive::Triangles, &big).1, 0);
    assert_eq!(draw(&mut gl, Primitive::Points, &[(1.05, 0.0)]), (0, 0));
    gl.enable(Cap::ScissorTest).unwrap();
    gl.scissor(16, 16, 32, 32).unwrap();
    assert_eq!(draw(&mut gl, Primitive::Points, &[(0.95, 0.0)]), (40, 0));
    gl.disable(Cap::ScissorTest).unwrap();
    gl.enable(Cap::PointSmooth).unwrap();
    let (_, outside) = draw(&mut gl, Primitive::Points, &[(0.95, 0.0)]);
    assert!(outside > 0, "smooth points reach past the viewport");
}

/// llvmpipe snaps a point's centre to 1/256 px before it places the
/// square: 10.9981 is in pixel 11, 10.998 in pixel 10; with an even side,
/// 10.4985 counts as 10.5 (measured, also in y, and at exact ties).
#[test]
fn point_centres_snap_to_a_256th_of_a_pixel() {
    let mut gl = ctx(32, 32);
    window_coords(&mut gl);
    let lit_columns = |gl: &mut Context, size: f32, x: f32, y: f32| {
        gl.clear(GL_COLOR_BUFFER_BIT).unwrap();
        gl.point_size(size).unwrap();
        gl.begin(Primitive::Points).unwrap();
        gl.vertex(x, y, 0.0, 1.0);
        gl.end().unwrap();
        let img = gl.read_image();
        let lit = |x: u32, y: u32| img.get_pixel(x, y).0 != [0, 0, 0, 0];
        let cols: Vec<u32> = (0..32).filter(|&c| (0..32).any(|r| lit(c, r))).collect();
        // Rows counted from the bottom, as GL does.
        let rows: Vec<u32> = (0..32)
            .filter(|&r| (0..32).any(|c| lit(c, 31 - r)))
            .collect();
        (cols, rows)
    };
    assert_eq!(lit_columns(&mut gl, 1.0, 10.998, 20.25).0, vec![10]);
    assert_eq!(lit_columns(&mut gl, 1.0, 10.9981, 20.25).0, vec![11]);
    assert_eq!(lit_columns(&mut gl, 1.0, 20.25, 10.9981).1, vec![11]);
    assert_eq!(lit_columns(&mut gl, 2.0, 10.498, 20.25).0, vec![9, 10]);
    assert_eq!(lit_columns(&mut gl, 2.0, 10.4985, 20.25).0, vec![10, 11]);
    assert_eq!(
        lit_columns(&mut gl, 3.0, 10.0, 10.0),
        (vec![9, 10, 11], vec![9, 10, 11])
    );
    // Exact ties round half away from zero in raster space (y down): up
    // in x, down in GL's y.
    let tie = 10.0 + 511.0 / 512.0;
    assert_eq!(lit_columns(&mut gl, 1.0, tie, 20.25).0, vec![11]);
    assert_eq!(lit_columns(&mut gl, 1.0, 20.25, tie).1, vec![10]);
}
